/* startup.c - reset and fault handling of the Cortex-M4F logger image.
 *
 * Reset: copy .data from flash, zero .bss, enable the FPU (CPACR CP10/CP11
 * full access, before any float instruction: the core is float), then run
 * main() and end the run through semihosting with main's return value, so
 * the emulator's exit status says whether the run completed.
 *
 * Every fault ends the run too (status 128 + exception number, and a line on
 * stderr with the faulting PC): without this a fault spins forever in QEMU.
 */
#include <stdint.h>
#include "semihost.h"
#include "board.h"

extern uint32_t __data_start, __data_end, __data_load, __bss_start, __bss_end;
extern uint32_t __stack_top, __stack_limit;

int main(void);
void Reset_Handler(void);
void Fault_Handler(void);
void Timer1_Handler(void);

#define CPACR (*(volatile uint32_t *)0xE000ED88u)
#define ICSR  (*(volatile uint32_t *)0xE000ED04u)

/* newlib's libc objects reference these even with -nostartfiles */
void _init(void) {}
void _fini(void) {}

void Reset_Handler(void)
{
    const uint32_t *src = &__data_load;
    for (uint32_t *d = &__data_start; d < &__data_end;) *d++ = *src++;
    for (uint32_t *b = &__bss_start; b < &__bss_end;) *b++ = 0;
    /* paint the stack so the high-water mark can be measured at exit */
    uint32_t *sp;
    __asm__ volatile("mov %0, sp" : "=r"(sp));
    for (uint32_t *p = &__stack_limit; p < sp - 16;) *p++ = STACK_PAINT;
    CPACR |= 0xFu << 20;
    __asm__ volatile("dsb\n\tisb" ::: "memory");
    sh_exit(main());
}

static void put_hex(char *p, uint32_t v)
{
    for (int i = 7; i >= 0; i--, v >>= 4) p[i] = "0123456789abcdef"[v & 15u];
}

/* Reached through the naked stub below with the stacked frame in r0. */
__attribute__((used)) static void fault_report(const uint32_t *frame)
{
    uint32_t exc = ICSR & 0x1FFu;
    char msg[] = "firmware: fault exception 0x........ at pc 0x........\n";
    put_hex(msg + 28, exc);
    put_hex(msg + 44, frame[6]);
    sh_write(sh_stderr(), msg, sizeof msg - 1);
    sh_exit(128 + (int)exc);
}

__attribute__((naked)) void Fault_Handler(void)
{
    __asm__ volatile(
        "tst lr, #4\n\t"
        "ite eq\n\t"
        "mrseq r0, msp\n\t"
        "mrsne r0, psp\n\t"
        "b fault_report\n\t");
}

typedef void (*vector_t)(void);

/* Cortex-M4 exceptions 1-15, then the mps2-an386 interrupts (timer 1 = IRQ 9,
 * the sample-rate tick of the bench image). */
__attribute__((section(".vectors"), used))
static const vector_t vectors[16 + BOARD_IRQS] = {
    [0] = (vector_t)(uintptr_t)&__stack_top,
    [1] = Reset_Handler,
    [2] = Fault_Handler,  /* NMI */
    [3] = Fault_Handler,  /* HardFault */
    [4] = Fault_Handler,  /* MemManage */
    [5] = Fault_Handler,  /* BusFault */
    [6] = Fault_Handler,  /* UsageFault */
    [11] = Fault_Handler, /* SVCall: not used */
    [12] = Fault_Handler, /* DebugMon: not used */
    [14] = Fault_Handler, /* PendSV: not used */
    [15] = Fault_Handler, /* SysTick: not used */
    [16 + TIMER1_IRQ] = Timer1_Handler,
};
