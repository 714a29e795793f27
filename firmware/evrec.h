/* evrec.h - an event record as a log of checked frames in one store slot,
 * readable after a power cut at any moment.
 *
 * A slot is erased (every byte 0xFF, hal.h) before its event starts. The
 * writer then appends 16-byte frames from offset 0, in order, each written
 * once:
 *   bytes 0-1    tag, little-endian: kind << 12 | arg
 *   bytes 2-13   payload: 3 little-endian u32 words, or 6 little-endian
 *                int16 samples
 *   bytes 14-15  check, little-endian: CRC-16/CCITT-FALSE (poly 0x1021,
 *                init 0xFFFF) of the record's seq (u32), the payload (bytes
 *                2-13), the frame's index in the slot (u16) and the tag
 *                (bytes 0-1), integers little-endian. A CRC of 0xFFFF is
 *                stored as 0x0000, so that erased bytes never pass for a
 *                check. (This order lets a PULSE frame's check run along
 *                as its samples arrive.)
 * Kinds (arg):
 *   EVREC_ID     frame 0 only (the layout version): magic EVREC_MAGIC, the
 *                caller's version, seq. Written first: a slot without it
 *                holds no record.
 *   EVREC_WORDS  (index of its first word in the caller's word list) 3 words
 *   EVREC_PULSE  (samples in it, 1..6) int16 samples, the rest 0xFFFF
 *   EVREC_SEAL   (0) the record is complete: pulse samples, frames before it
 * The check binds a frame to its record (seq) and to its place (index), so a
 * frame left over from another event or copied elsewhere fails it.
 *
 * Power cuts. A record is the frames from 0 up to the first that is erased,
 * fails its check, or is out of order. A write cut part way leaves a frame
 * that fails its check: where the store programs bytes in order its check
 * (the last two bytes) is still erased, and any other partial state passes
 * the CRC with probability 2^-16. So after a cut the slot holds a valid
 * record of every frame written before it, and the missing seal says it was
 * cut.
 */
#ifndef EVREC_H
#define EVREC_H

#include <stdint.h>

#define EVREC_FRAME 16u          /* bytes per frame (the store's write unit, hal.h) */
#define EVREC_WORDS_PER 3u       /* words in a WORDS frame */
#define EVREC_SAMPLES_PER 6u     /* samples in a PULSE frame */
#define EVREC_MAGIC 0x56455343u  /* "CSEV" little-endian */

enum { EVREC_ID = 1, EVREC_WORDS = 2, EVREC_PULSE = 3, EVREC_SEAL = 4 };

typedef struct {
    uint32_t base;       /* slot offset in the store */
    uint32_t seq;        /* the record's sequence number (in every check) */
    uint16_t crc_seq;    /* the check's CRC register after seq */
    uint32_t next;       /* frames written */
    uint32_t cap;        /* frames the slot holds */
    int ok;              /* 0 once a write failed: nothing more is written */
    uint32_t pulse_n;    /* samples in written PULSE frames */
    uint32_t fill;       /* samples waiting in pulse[] */
    uint32_t pulse_crc;  /* the check's CRC register over seq and them */
    _Alignas(4) uint8_t pulse[EVREC_FRAME];   /* the PULSE frame being filled (bytes 2-13) */
} evrec_writer_t;

/* Start a record in the erased slot at base (cap frames) and write its ID
 * frame. Returns 0, or -1 when the write failed (w->ok = 0). */
int evrec_open(evrec_writer_t *w, uint32_t base, uint32_t cap, uint32_t seq, uint32_t version);

/* Append a WORDS frame: words[0..n) (n <= 3) as the words first.. of the
 * list. Returns 0, or -1 (not written: failed before, store error, full). */
int evrec_words(evrec_writer_t *w, uint32_t first, const uint32_t *words, uint32_t n);

/* Write the buffered samples (if any) as a PULSE frame. Returns 0 or -1. */
int evrec_pulse_flush(evrec_writer_t *w);

/* Write the SEAL frame. Returns 0 or -1. */
int evrec_seal(evrec_writer_t *w);

/* ---- reading ------------------------------------------------------------ */

typedef struct {
    const uint8_t *p;
    uint32_t frames;     /* whole frames in the bytes */
    uint32_t i;          /* next frame */
    uint32_t seq, version;
    uint16_t crc_seq;
    uint32_t pulse_n;    /* samples in the PULSE frames read so far */
    int sealed;          /* the SEAL frame was read (and agrees) */
} evrec_reader_t;

/* Open the record in bytes[0..n): its ID frame. Returns 0, or -1 when frame
 * 0 is erased, fails its check or is no ID frame. */
int evrec_read_open(evrec_reader_t *r, const uint8_t *bytes, uint32_t n);

/* The next frame after the ID: 1 with its kind, arg and payload (12 bytes),
 * 0 at the end of the record (erased, failed check, a frame out of place,
 * or after the seal). */
int evrec_read_next(evrec_reader_t *r, unsigned *kind, unsigned *arg, const uint8_t **payload);

/* CRC-16/CCITT-FALSE (poly 0x1021, MSB first, no reflection) of p[0..n)
 * continued from crc (start: 0xFFFF). */
uint16_t evrec_crc16(uint16_t crc, const uint8_t *p, uint32_t n);

/* One byte b into the CRC register c, by the table of the byte-wise
 * division by x^16 + x^12 + x^5 + 1 (entry i: the register after shifting
 * byte i out of its top). tests/firmware/test_evrec.c checks the table
 * against the bit-by-bit definition and the catalogue's check value, 0x29B1
 * for "123456789". */
extern const uint16_t evrec_crc_table[256];
static inline uint32_t evrec_crc_byte(uint32_t c, uint32_t b)
{
    return ((c << 8) & 0xFFFFu) ^ evrec_crc_table[((c >> 8) ^ b) & 0xFFu];
}

uint32_t evrec_get32(const uint8_t *p);
void evrec_put32(uint8_t *p, uint32_t v);

/* Buffer one pulse sample. Returns 1 when a frame's worth waits: the
 * caller writes it with evrec_pulse_flush in this tick or a later one
 * (before the next sample). */
static inline int evrec_pulse(evrec_writer_t *w, int16_t v)
{
    uint8_t *p = w->pulse + 2 + 2 * w->fill;
    p[0] = (uint8_t)(uint16_t)v;
    p[1] = (uint8_t)((uint16_t)v >> 8);
    w->pulse_crc = evrec_crc_byte(evrec_crc_byte(w->pulse_crc, p[0]), p[1]);
    return ++w->fill == EVREC_SAMPLES_PER;
}

#endif
