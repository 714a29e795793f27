/* logger_rec.c - the logger's event record: its field table, written frame
 * by frame into the store, and read back (see logger.h, evrec.h). */
#include "logger_rec.h"

#define LREC_ENTRY_(member, type, part) FIELD_ENTRY(logger_report_t, member, type, part),
const field_t logger_rec_fields[LOGGER_REC_FIELDS_N] = { LOGGER_REC_FIELDS(LREC_ENTRY_) };

_Static_assert(LREC_HEAD_FRAMES + 2 < EVREC_SAMPLES_PER,
               "the head (the trigger tick, a time step, its frames: one per pulse tick) is written before the first "
               "pulse frame fills");

/* Fields [first, end) of a part. */
static uint32_t part_first(int part) { return part == LREC_HEAD ? 0 : LOGGER_REC_HEAD_N; }
static uint32_t part_end(int part) { return part == LREC_HEAD ? LOGGER_REC_HEAD_N : LOGGER_REC_FIELDS_N; }

void lrec_class(logger_report_t *r)
{
    const char *c = asi_class(r->asi);
    int i = 0;
    for (; c[i] && i < (int)sizeof r->asi_class - 1; i++) r->asi_class[i] = c[i];
    r->asi_class[i] = 0;
}

/* ---- writing -------------------------------------------------------------- */

void lrec_init(logger_t *lg)
{
    uint32_t unit = hal_store_erase_size();
    int usable = unit >= EVREC_FRAME && (unit & (unit - 1)) == 0 && LOGGER_SLOT_BYTES % unit == 0;
    lg->slots = usable ? hal_store_size() / LOGGER_SLOT_BYTES : 0;
    lg->erase_units = usable ? LOGGER_SLOT_BYTES / unit : 0;
    lg->seq = 0;
    lg->rec_w.ok = 0;
    for (uint32_t i = 0; i < lg->slots; i++) {
        uint8_t id[EVREC_FRAME];
        evrec_reader_t r;
        if (hal_store_read(i * LOGGER_SLOT_BYTES, id, sizeof id) == 0 && evrec_read_open(&r, id, sizeof id) == 0 &&
            r.version == LOGGER_REC_VERSION && r.seq > lg->seq)
            lg->seq = r.seq;
    }
    for (uint32_t k = 0; k < lg->erase_units; k++) lrec_erase(lg, k);
}

static uint32_t slot_of(const logger_t *lg, uint32_t seq)
{
    return ((seq - 1u) % lg->slots) * LOGGER_SLOT_BYTES;
}

void lrec_open(logger_t *lg)
{
    if (!lg->slots) {
        lg->rec_w.ok = 0;
        return;
    }
    evrec_open(&lg->rec_w, slot_of(lg, lg->seq), LOGGER_SLOT_FRAMES, lg->seq, LOGGER_REC_VERSION);
}

int lrec_pulse(logger_t *lg, cs_real fx)
{
    evrec_writer_t *w = &lg->rec_w;
    if (!w->ok || w->pulse_n + w->fill >= LOGGER_PULSE_MAX) return 0;
    cs_real q = fx * (cs_real)(1.0 / LOGGER_PULSE_LSB_G);
    int32_t v = q > (cs_real)32767 ? 32767 : q < (cs_real)-32767 ? -32767
              : (int32_t)(q + (q < 0 ? (cs_real)-0.5 : (cs_real)0.5));
    return evrec_pulse(w, (int16_t)v);
}

void lrec_pulse_flush(logger_t *lg)
{
    evrec_pulse_flush(&lg->rec_w);
    lg->rec.pulse_n = lg->rec_w.pulse_n;
}

void lrec_frame(logger_t *lg, int part, uint32_t k)
{
    uint32_t first = part_first(part) + EVREC_WORDS_PER * k, end = part_end(part);
    if (first >= end) return;
    uint32_t n = end - first < EVREC_WORDS_PER ? end - first : EVREC_WORDS_PER;
    uint32_t w[EVREC_WORDS_PER];
    fields_put(logger_rec_fields, first, n, &lg->rec, w);
    evrec_words(&lg->rec_w, first, w, n);
}

void lrec_seal(logger_t *lg)
{
    evrec_seal(&lg->rec_w);
    lg->rec.stored = lg->rec_w.ok;
}

void lrec_erase(logger_t *lg, uint32_t k)
{
    if (lg->slots) hal_store_erase(slot_of(lg, lg->seq + 1u) + k * (LOGGER_SLOT_BYTES / lg->erase_units));
}

/* ---- reading -------------------------------------------------------------- */

int logger_rec_decode(const uint8_t *bytes, uint32_t n, logger_report_t *rep, cs_real *pulse_out, uint32_t pulse_cap)
{
    static const logger_report_t none;
    evrec_reader_t rd;
    if (evrec_read_open(&rd, bytes, n) != 0 || rd.version != LOGGER_REC_VERSION) return -1;
    logger_report_t r = none;
    uint32_t words[LOGGER_REC_FIELDS_N];
    uint8_t have[LOGGER_REC_FIELDS_N] = {0};
    unsigned kind, arg;
    const uint8_t *p;
    while (evrec_read_next(&rd, &kind, &arg, &p)) {
        if (kind == EVREC_PULSE) {
            if (rd.pulse_n > LOGGER_PULSE_MAX) break;   /* more than a record holds: not ours */
            for (uint32_t i = rd.pulse_n - arg, j = 0; j < arg; i++, j++) {
                int16_t v = (int16_t)(uint16_t)(p[2 * j] | p[2 * j + 1] << 8);
                if (pulse_out && i < pulse_cap) pulse_out[i] = (cs_real)((double)v * LOGGER_PULSE_LSB_G);
            }
            r.pulse_n = rd.pulse_n;
        } else if (arg < LOGGER_REC_FIELDS_N) {
            uint32_t end = part_end(logger_rec_fields[arg].part);
            for (uint32_t j = 0; j < EVREC_WORDS_PER && arg + j < end; j++) {
                words[arg + j] = evrec_get32(p + 4 * j);
                have[arg + j] = 1;
            }
        }
    }
    for (uint32_t k = 0; k < LOGGER_REC_FIELDS_N; k++)
        if (have[k]) fields_get(logger_rec_fields, k, 1, &words[k], &r);
    r.seq = rd.seq;
    r.triggered = 1;
    r.stored = rd.sealed;
    r.cut = !rd.sealed;
    if (r.n_pred > PREDICT_MAX) r.n_pred = PREDICT_MAX;
    lrec_class(&r);
    *rep = r;
    return (int)r.pulse_n;
}
