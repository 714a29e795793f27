/* fuzz_rec_decode.c - logger_rec_decode() (firmware/logger.c) on arbitrary
 * bytes: an event record as read back from a store that may hold anything
 * (erased, interrupted, worn, or another program's data).
 *
 * The bytes are the whole buffer (ASan sees any read past it); the pulse
 * buffer has a capacity taken from the input, allocated to that size.
 * Invariants: -1, or a pulse count within LOGGER_PULSE_MAX that the bytes
 * can hold (6 samples per 16-byte frame after the ID frame); a record
 * either sealed (stored) or cut; decoded pulse samples finite within +-32768
 * counts; at most PREDICT_MAX predictions; a terminated ASI class.
 */
#include "fuzz_util.h"
#include "logger.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size > 2 * LOGGER_SLOT_BYTES) return 0;
    uint32_t cap = (uint32_t)(size % (LOGGER_PULSE_MAX + 1u));
    cs_real *pulse = malloc((cap ? cap : 1) * sizeof *pulse);
    if (!pulse) return 0;
    logger_report_t rep;
    int np = logger_rec_decode(data, (uint32_t)size, &rep, cap ? pulse : NULL, cap);
    if (getenv("FZ_VERBOSE")) fprintf(stderr, "%zu bytes: %d pulse samples\n", size, np);
    if (np >= 0) {
        FZ_CHECK((uint32_t)np <= LOGGER_PULSE_MAX && EVREC_FRAME * (1u + ((uint32_t)np + 5u) / 6u) <= size,
                 "%d pulse samples from %zu bytes", np, size);
        FZ_CHECK(rep.pulse_n == (uint32_t)np && rep.stored == !rep.cut && rep.triggered, "report fields");
        FZ_CHECK(rep.n_pred <= PREDICT_MAX, "%u predictions", rep.n_pred);
        FZ_CHECK(memchr(rep.asi_class, 0, sizeof rep.asi_class), "class not terminated");
        for (uint32_t i = 0; i < (uint32_t)np && i < cap; i++)
            FZ_CHECK(isfinite((double)pulse[i]) && fabs((double)pulse[i]) <= 32768 * LOGGER_PULSE_LSB_G * 1.0001,
                     "pulse %u = %g", i, (double)pulse[i]);
    }
    free(pulse);
    return 0;
}
