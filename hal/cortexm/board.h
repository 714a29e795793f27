/* board.h - the bench board (ARM MPS2 with the AN386 Cortex-M4 image, as
 * emulated by QEMU's mps2-an386): the peripherals the bench image uses.
 *
 * CMSDK APB timers: 32-bit down-counters clocked at 25 MHz. Timer 0 runs
 * free and measures work (under QEMU -icount shift=0 one instruction takes
 * 1 ns of virtual time, so the timer moves once per 40 instructions);
 * timer 1 interrupts at the sampling rate to pace the bench run.
 */
#ifndef BOARD_H
#define BOARD_H

#include <stdint.h>

#define BOARD_CLOCK_HZ 25000000u
#define BOARD_IRQS     32
#define TIMER0_BASE    0x40000000u
#define TIMER1_BASE    0x40001000u
#define TIMER1_IRQ     9
#define ICOUNT_INSNS_PER_TICK 40u   /* -icount shift=0: 1 ns per instruction */
#define STACK_PAINT    0x5AC45AC4u  /* unused stack words hold this */

typedef struct {
    volatile uint32_t ctrl, value, reload, intstatus;
} cmsdk_timer_t;

#define TIMER0 ((cmsdk_timer_t *)TIMER0_BASE)
#define TIMER1 ((cmsdk_timer_t *)TIMER1_BASE)
enum { TIMER_EN = 1u << 0, TIMER_IRQEN = 1u << 3 };

#define NVIC_ISER0 (*(volatile uint32_t *)0xE000E100u)

#endif
