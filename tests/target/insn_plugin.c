/* insn_plugin.c - a QEMU TCG plugin that counts executed guest instructions
 * per translation block start address (the bench's profile and an exact
 * cross-check of the timer-based count).
 *
 *   qemu-system-arm ... -plugin build/target/insn_plugin.so,out=FILE
 *
 * At exit FILE gets one line per block: "ADDR_HEX INSTRUCTIONS" (executions
 * x block length), and a last line "total N". tests/bench/target.sh maps
 * the addresses to functions with nm. Debian's QEMU 7.2 ships no
 * qemu-plugin.h, so the few API functions (plugin API version 1) used are
 * declared here.
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef uint64_t qemu_plugin_id_t;
struct qemu_plugin_tb;
typedef struct qemu_info_t qemu_info_t;
enum qemu_plugin_op { QEMU_PLUGIN_INLINE_ADD_U64 };
typedef void (*tb_trans_cb_t)(qemu_plugin_id_t id, struct qemu_plugin_tb *tb);
typedef void (*udata_cb_t)(qemu_plugin_id_t id, void *userdata);

void qemu_plugin_register_vcpu_tb_trans_cb(qemu_plugin_id_t id, tb_trans_cb_t cb);
void qemu_plugin_register_vcpu_tb_exec_inline(struct qemu_plugin_tb *tb, enum qemu_plugin_op op, void *ptr, uint64_t imm);
void qemu_plugin_register_atexit_cb(qemu_plugin_id_t id, udata_cb_t cb, void *userdata);
size_t qemu_plugin_tb_n_insns(const struct qemu_plugin_tb *tb);
uint64_t qemu_plugin_tb_vaddr(const struct qemu_plugin_tb *tb);

__attribute__((visibility("default"))) int qemu_plugin_version = 1;

#define SLOTS (1u << 16)   /* open addressing, by block address */
static struct { uint64_t addr, insns; } slot[SLOTS];
static char out_path[512] = "insn_profile.txt";

static uint64_t *counter(uint64_t addr)
{
    uint32_t h = (uint32_t)(addr * 2654435761u) & (SLOTS - 1);
    while (slot[h].addr && slot[h].addr != addr + 1) h = (h + 1) & (SLOTS - 1);
    slot[h].addr = addr + 1;   /* 0 marks a free slot */
    return &slot[h].insns;
}

static void on_trans(qemu_plugin_id_t id, struct qemu_plugin_tb *tb)
{
    (void)id;
    uint64_t *c = counter(qemu_plugin_tb_vaddr(tb));
    qemu_plugin_register_vcpu_tb_exec_inline(tb, QEMU_PLUGIN_INLINE_ADD_U64, c, qemu_plugin_tb_n_insns(tb));
}

static void on_exit_cb(qemu_plugin_id_t id, void *u)
{
    (void)id; (void)u;
    FILE *f = fopen(out_path, "w");
    uint64_t total = 0;
    if (!f) return;
    for (uint32_t i = 0; i < SLOTS; i++)
        if (slot[i].addr && slot[i].insns) {
            fprintf(f, "%llx %llu\n", (unsigned long long)(slot[i].addr - 1), (unsigned long long)slot[i].insns);
            total += slot[i].insns;
        }
    fprintf(f, "total %llu\n", (unsigned long long)total);
    fclose(f);
}

__attribute__((visibility("default")))
int qemu_plugin_install(qemu_plugin_id_t id, const qemu_info_t *info, int argc, char **argv)
{
    (void)info;
    for (int i = 0; i < argc; i++)
        if (!strncmp(argv[i], "out=", 4)) snprintf(out_path, sizeof out_path, "%s", argv[i] + 4);
    qemu_plugin_register_vcpu_tb_trans_cb(id, on_trans);
    qemu_plugin_register_atexit_cb(id, on_exit_cb, NULL);
    return 0;
}
