/* evrec.c - the event record's checked frames (see evrec.h). */
#include "evrec.h"
#include "hal.h"

const uint16_t evrec_crc_table[256] = {
    0x0000, 0x1021, 0x2042, 0x3063, 0x4084, 0x50A5, 0x60C6, 0x70E7,
    0x8108, 0x9129, 0xA14A, 0xB16B, 0xC18C, 0xD1AD, 0xE1CE, 0xF1EF,
    0x1231, 0x0210, 0x3273, 0x2252, 0x52B5, 0x4294, 0x72F7, 0x62D6,
    0x9339, 0x8318, 0xB37B, 0xA35A, 0xD3BD, 0xC39C, 0xF3FF, 0xE3DE,
    0x2462, 0x3443, 0x0420, 0x1401, 0x64E6, 0x74C7, 0x44A4, 0x5485,
    0xA56A, 0xB54B, 0x8528, 0x9509, 0xE5EE, 0xF5CF, 0xC5AC, 0xD58D,
    0x3653, 0x2672, 0x1611, 0x0630, 0x76D7, 0x66F6, 0x5695, 0x46B4,
    0xB75B, 0xA77A, 0x9719, 0x8738, 0xF7DF, 0xE7FE, 0xD79D, 0xC7BC,
    0x48C4, 0x58E5, 0x6886, 0x78A7, 0x0840, 0x1861, 0x2802, 0x3823,
    0xC9CC, 0xD9ED, 0xE98E, 0xF9AF, 0x8948, 0x9969, 0xA90A, 0xB92B,
    0x5AF5, 0x4AD4, 0x7AB7, 0x6A96, 0x1A71, 0x0A50, 0x3A33, 0x2A12,
    0xDBFD, 0xCBDC, 0xFBBF, 0xEB9E, 0x9B79, 0x8B58, 0xBB3B, 0xAB1A,
    0x6CA6, 0x7C87, 0x4CE4, 0x5CC5, 0x2C22, 0x3C03, 0x0C60, 0x1C41,
    0xEDAE, 0xFD8F, 0xCDEC, 0xDDCD, 0xAD2A, 0xBD0B, 0x8D68, 0x9D49,
    0x7E97, 0x6EB6, 0x5ED5, 0x4EF4, 0x3E13, 0x2E32, 0x1E51, 0x0E70,
    0xFF9F, 0xEFBE, 0xDFDD, 0xCFFC, 0xBF1B, 0xAF3A, 0x9F59, 0x8F78,
    0x9188, 0x81A9, 0xB1CA, 0xA1EB, 0xD10C, 0xC12D, 0xF14E, 0xE16F,
    0x1080, 0x00A1, 0x30C2, 0x20E3, 0x5004, 0x4025, 0x7046, 0x6067,
    0x83B9, 0x9398, 0xA3FB, 0xB3DA, 0xC33D, 0xD31C, 0xE37F, 0xF35E,
    0x02B1, 0x1290, 0x22F3, 0x32D2, 0x4235, 0x5214, 0x6277, 0x7256,
    0xB5EA, 0xA5CB, 0x95A8, 0x8589, 0xF56E, 0xE54F, 0xD52C, 0xC50D,
    0x34E2, 0x24C3, 0x14A0, 0x0481, 0x7466, 0x6447, 0x5424, 0x4405,
    0xA7DB, 0xB7FA, 0x8799, 0x97B8, 0xE75F, 0xF77E, 0xC71D, 0xD73C,
    0x26D3, 0x36F2, 0x0691, 0x16B0, 0x6657, 0x7676, 0x4615, 0x5634,
    0xD94C, 0xC96D, 0xF90E, 0xE92F, 0x99C8, 0x89E9, 0xB98A, 0xA9AB,
    0x5844, 0x4865, 0x7806, 0x6827, 0x18C0, 0x08E1, 0x3882, 0x28A3,
    0xCB7D, 0xDB5C, 0xEB3F, 0xFB1E, 0x8BF9, 0x9BD8, 0xABBB, 0xBB9A,
    0x4A75, 0x5A54, 0x6A37, 0x7A16, 0x0AF1, 0x1AD0, 0x2AB3, 0x3A92,
    0xFD2E, 0xED0F, 0xDD6C, 0xCD4D, 0xBDAA, 0xAD8B, 0x9DE8, 0x8DC9,
    0x7C26, 0x6C07, 0x5C64, 0x4C45, 0x3CA2, 0x2C83, 0x1CE0, 0x0CC1,
    0xEF1F, 0xFF3E, 0xCF5D, 0xDF7C, 0xAF9B, 0xBFBA, 0x8FD9, 0x9FF8,
    0x6E17, 0x7E36, 0x4E55, 0x5E74, 0x2E93, 0x3EB2, 0x0ED1, 0x1EF0,
};

uint16_t evrec_crc16(uint16_t crc, const uint8_t *p, uint32_t n)
{
    uint32_t c = crc;
    for (uint32_t i = 0; i < n; i++) c = evrec_crc_byte(c, p[i]);
    return (uint16_t)c;
}

static uint16_t crc_of_seq(uint32_t seq)
{
    uint8_t b[4];
    evrec_put32(b, seq);
    return evrec_crc16(0xFFFFu, b, 4);
}

uint32_t evrec_get32(const uint8_t *p)
{
    return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24;
}

void evrec_put32(uint8_t *p, uint32_t v)
{
    p[0] = (uint8_t)v;
    p[1] = (uint8_t)(v >> 8);
    p[2] = (uint8_t)(v >> 16);
    p[3] = (uint8_t)(v >> 24);
}

/* The CRC register after seq and the payload p[0..n), from crc (after seq). */
static uint32_t crc_payload(uint32_t crc, const uint8_t *p, uint32_t n)
{
    for (uint32_t k = 0; k < n; k++) crc = evrec_crc_byte(crc, p[k]);
    return crc;
}

/* The check from the register after seq and payload: index i, tag bytes. */
static uint16_t check_end(uint32_t c, uint32_t i, const uint8_t *f)
{
    c = evrec_crc_byte(evrec_crc_byte(c, i & 0xFFu), (i >> 8) & 0xFFu);
    c = evrec_crc_byte(evrec_crc_byte(c, f[0]), f[1]);
    return c == 0xFFFFu ? 0 : (uint16_t)c;
}

/* Write frame f (payload in bytes 2-13, crc = the register after seq and
 * it) with this tag at the next index. */
static int put_frame(evrec_writer_t *w, unsigned kind, unsigned arg, uint8_t f[EVREC_FRAME], uint32_t crc)
{
    if (!w->ok || w->next >= w->cap) return -1;
    uint32_t tag = (uint32_t)kind << 12 | (arg & 0xFFFu);
    f[0] = (uint8_t)tag;
    f[1] = (uint8_t)(tag >> 8);
    uint16_t c = check_end(crc, w->next, f);
    f[14] = (uint8_t)c;
    f[15] = (uint8_t)(c >> 8);
    if (hal_store_write(w->base + EVREC_FRAME * w->next, f, EVREC_FRAME) != 0) {
        w->ok = 0;
        return -1;
    }
    w->next++;
    return 0;
}

static int put_words(evrec_writer_t *w, unsigned kind, unsigned arg, const uint32_t *words, uint32_t n)
{
    _Alignas(4) uint8_t f[EVREC_FRAME];   /* aligned: a port may copy words */
    for (uint32_t i = 0; i < EVREC_WORDS_PER; i++) evrec_put32(f + 2 + 4 * i, i < n ? words[i] : 0xFFFFFFFFu);
    return put_frame(w, kind, arg, f, crc_payload(w->crc_seq, f + 2, 12));
}

int evrec_open(evrec_writer_t *w, uint32_t base, uint32_t cap, uint32_t seq, uint32_t version)
{
    w->base = base;
    w->cap = cap;
    w->seq = seq;
    w->crc_seq = crc_of_seq(seq);
    w->next = 0;
    w->ok = 1;
    w->pulse_n = w->fill = 0;
    w->pulse_crc = w->crc_seq;
    const uint32_t id[3] = {EVREC_MAGIC, version, seq};
    return put_words(w, EVREC_ID, version, id, 3);
}

int evrec_words(evrec_writer_t *w, uint32_t first, const uint32_t *words, uint32_t n)
{
    return put_words(w, EVREC_WORDS, first, words, n);
}

int evrec_pulse_flush(evrec_writer_t *w)
{
    uint32_t n = w->fill;
    if (!n) return 0;
    for (uint32_t i = 2 + 2 * n; i < 14; i++) w->pulse[i] = 0xFF;
    uint32_t crc = crc_payload(w->pulse_crc, w->pulse + 2 + 2 * n, 12 - 2 * n);
    w->fill = 0;
    w->pulse_crc = w->crc_seq;
    if (put_frame(w, EVREC_PULSE, n, w->pulse, crc) != 0) return -1;
    w->pulse_n += n;
    return 0;
}

int evrec_seal(evrec_writer_t *w)
{
    const uint32_t s[3] = {w->pulse_n, w->next, ~EVREC_MAGIC};
    return put_words(w, EVREC_SEAL, 0, s, 3);
}

/* ---- reading ------------------------------------------------------------ */

/* Frame i of the record: its tag, or -1 when it is no valid frame. */
static int frame_tag(const evrec_reader_t *r, uint32_t i)
{
    if (i >= r->frames) return -1;
    const uint8_t *f = r->p + EVREC_FRAME * i;
    uint16_t stored = (uint16_t)(f[14] | f[15] << 8);
    if (stored == 0xFFFFu || stored != check_end(crc_payload(r->crc_seq, f + 2, 12), i, f)) return -1;
    return f[0] | f[1] << 8;
}

int evrec_read_open(evrec_reader_t *r, const uint8_t *bytes, uint32_t n)
{
    r->p = bytes;
    r->frames = n / EVREC_FRAME;
    r->i = 1;
    r->pulse_n = 0;
    r->sealed = 0;
    if (r->frames == 0 || evrec_get32(bytes + 2) != EVREC_MAGIC) return -1;
    r->version = evrec_get32(bytes + 6);
    r->seq = evrec_get32(bytes + 10);
    r->crc_seq = crc_of_seq(r->seq);
    int tag = frame_tag(r, 0);
    if (tag < 0 || (unsigned)tag >> 12 != EVREC_ID || ((unsigned)tag & 0xFFFu) != (r->version & 0xFFFu)) return -1;
    return 0;
}

int evrec_read_next(evrec_reader_t *r, unsigned *kind, unsigned *arg, const uint8_t **payload)
{
    if (r->sealed) return 0;
    int tag = frame_tag(r, r->i);
    if (tag < 0) return 0;
    const uint8_t *p = r->p + EVREC_FRAME * r->i + 2;
    unsigned k = (unsigned)tag >> 12, a = (unsigned)tag & 0xFFFu;
    if (k == EVREC_SEAL) {
        r->sealed = evrec_get32(p) == r->pulse_n && evrec_get32(p + 4) == r->i && evrec_get32(p + 8) == ~EVREC_MAGIC;
        return 0;
    }
    if (k == EVREC_PULSE && (a == 0 || a > EVREC_SAMPLES_PER)) return 0;
    if (k != EVREC_WORDS && k != EVREC_PULSE) return 0;
    if (k == EVREC_PULSE) r->pulse_n += a;
    r->i++;
    *kind = k;
    *arg = a;
    *payload = p;
    return 1;
}
