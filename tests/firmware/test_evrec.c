/* test_evrec - the event record's frames (firmware/evrec.h) through the
 * host HAL's store.
 *
 * References: the CRC-16/CCITT-FALSE catalogue check value (0x29B1 for
 * "123456789") and a bit-by-bit CRC written here from the polynomial; frames
 * laid out by hand from the header's byte table; and the reader's end
 * conditions, each made by damaging one frame of a written record.
 */
#include <string.h>
#include "check.h"
#include "evrec.h"
#include "host/hal_host.h"

/* The definition: MSB first, polynomial 0x1021, one bit at a time. */
static uint16_t crc_bitwise(uint16_t c, const uint8_t *p, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        c ^= (uint16_t)(p[i] << 8);
        for (int b = 0; b < 8; b++) c = (uint16_t)(c & 0x8000 ? (c << 1) ^ 0x1021 : c << 1);
    }
    return c;
}

static void crc_case(void)
{
    const uint8_t check[] = "123456789";
    uint16_t c = evrec_crc16(0xFFFF, check, 9);
    CHECK(c == 0x29B1, "CRC-16/CCITT-FALSE check value: %#x", c);
    int bad = 0;
    for (int i = 0; i < 256; i++) {
        uint8_t b = (uint8_t)i;
        bad += evrec_crc_table[i] != crc_bitwise(0, &b, 1);
    }
    CHECK(bad == 0, "every table entry is the bitwise CRC of its byte (%d differ)", bad);
    uint8_t buf[64];
    for (int i = 0; i < 64; i++) buf[i] = (uint8_t)(i * 37 + 11);
    CHECK(evrec_crc16(0x1234, buf, 64) == crc_bitwise(0x1234, buf, 64), "table CRC = bitwise CRC on 64 bytes");
}

/* The frame of a record, by hand from the layout in evrec.h. */
static void put16(uint8_t *p, unsigned v) { p[0] = (uint8_t)v; p[1] = (uint8_t)(v >> 8); }

static void hand_frame(uint8_t f[16], unsigned kind, unsigned arg, const uint8_t payload[12], uint32_t seq, unsigned i)
{
    put16(f, kind << 12 | arg);
    memcpy(f + 2, payload, 12);
    uint8_t s[4], ix[2];
    evrec_put32(s, seq);
    put16(ix, i);
    uint16_t c = evrec_crc16(evrec_crc16(evrec_crc16(evrec_crc16(0xFFFF, s, 4), f + 2, 12), ix, 2), f, 2);
    put16(f + 14, c == 0xFFFF ? 0 : c);
}

static void open_store(void)
{
    static double x[1];
    static hal_host_arrays_t a = {1, 1e4, {x, NULL, NULL}, NULL, 0, 0, 0};
    static hal_host_feed_t feed;
    hal_host_feed_arrays(&feed, &a);
    hal_host_open(&feed, NULL);
}

static void writer_case(void)
{
    open_store();
    evrec_writer_t w;
    CHECK(evrec_open(&w, 1024, 8, 77, 4) == 0, "open: ID frame written");
    uint8_t id[12], f[16];
    evrec_put32(id, EVREC_MAGIC);
    evrec_put32(id + 4, 4);
    evrec_put32(id + 8, 77);
    hand_frame(f, EVREC_ID, 4, id, 77, 0);
    CHECK(!memcmp(hal_host_store() + 1024, f, 16), "ID frame: the bytes of the layout (magic, version, seq, check)");
    const uint32_t words[2] = {0x11223344u, 0xA0B0C0D0u};
    CHECK(evrec_words(&w, 5, words, 2) == 0, "words frame written");
    uint8_t pw[12];
    evrec_put32(pw, words[0]);
    evrec_put32(pw + 4, words[1]);
    evrec_put32(pw + 8, 0xFFFFFFFFu);
    hand_frame(f, EVREC_WORDS, 5, pw, 77, 1);
    CHECK(!memcmp(hal_host_store() + 1024 + 16, f, 16), "WORDS frame: first-word index in the tag, unused word erased");
    int full = 0;
    for (int k = 0; k < 8; k++) full = evrec_pulse(&w, (int16_t)(-1000 * k - 7)) ? (evrec_pulse_flush(&w), 1) : full;
    CHECK(full && w.pulse_n == 6 && w.fill == 2, "pulse: a frame per 6 samples, 2 waiting (%u, %u)", w.pulse_n, w.fill);
    CHECK(evrec_pulse_flush(&w) == 0 && w.pulse_n == 8, "flush: a short frame of the 2");
    uint8_t pp[12];
    memset(pp, 0xFF, sizeof pp);
    put16(pp, (uint16_t)(int16_t)-6007);
    put16(pp + 2, (uint16_t)(int16_t)-7007);
    hand_frame(f, EVREC_PULSE, 2, pp, 77, 3);
    CHECK(!memcmp(hal_host_store() + 1024 + 48, f, 16), "short PULSE frame: its count in the tag, the rest erased");
    CHECK(evrec_seal(&w) == 0 && w.next == 5, "seal: frame 4");

    evrec_reader_t r;
    unsigned kind, arg;
    const uint8_t *p;
    CHECK(evrec_read_open(&r, hal_host_store() + 1024, 4096) == 0 && r.seq == 77 && r.version == 4,
          "reader: ID, seq, version");
    int n = 0, ok = 1;
    while (evrec_read_next(&r, &kind, &arg, &p)) {
        static const unsigned want[3][2] = {{EVREC_WORDS, 5}, {EVREC_PULSE, 6}, {EVREC_PULSE, 2}};
        ok &= n < 3 && kind == want[n][0] && arg == want[n][1];
        n++;
    }
    CHECK(ok && n == 3 && r.sealed && r.pulse_n == 8, "reader: words, pulse 6, pulse 2, then the seal (%d frames)", n);

    /* a full slot refuses more frames without losing what it has */
    CHECK(evrec_words(&w, 0, words, 1) == 0 && evrec_words(&w, 0, words, 1) == 0 && evrec_words(&w, 0, words, 1) == 0,
          "frames 5..7 written");
    CHECK(evrec_words(&w, 0, words, 1) == -1 && w.next == 8, "the 9th frame of an 8-frame slot refused");
}

/* One written record, damaged one way at a time. */
static void reader_end_case(void)
{
    open_store();
    evrec_writer_t w;
    evrec_open(&w, 0, 256, 9, 4);
    for (int k = 0; k < 30; k++)
        if (evrec_pulse(&w, (int16_t)k)) evrec_pulse_flush(&w);
    evrec_seal(&w);   /* frames: ID, 5 pulse frames, seal */
    static uint8_t img[4096], bad[4096];
    memcpy(img, hal_host_store(), sizeof img);
    evrec_reader_t r;
    unsigned kind, arg;
    const uint8_t *p;
#define FRAMES_OF(buf, out) do { out = 0; if (evrec_read_open(&r, buf, sizeof buf) == 0) { out = 1; \
        while (evrec_read_next(&r, &kind, &arg, &p)) out++; } } while (0)
    int n;
    FRAMES_OF(img, n);
    CHECK(n == 6 && r.sealed, "intact: ID + 5 pulse frames, sealed");
    memcpy(bad, img, sizeof bad);
    bad[3 * 16 + 7] ^= 0x04;   /* a bit in frame 3's payload */
    FRAMES_OF(bad, n);
    CHECK(n == 3 && !r.sealed && r.pulse_n == 12, "a flipped bit: the record ends before that frame, not sealed");
    memcpy(bad, img, sizeof bad);
    memset(bad + 2 * 16 + 9, 0xFF, 7);   /* frame 2 torn after 9 bytes */
    FRAMES_OF(bad, n);
    CHECK(n == 2 && !r.sealed, "a torn frame (tail erased): the record ends before it");
    memcpy(bad, img, sizeof bad);
    memcpy(bad + 2 * 16, img + 4 * 16, 16);   /* frame 4 copied to place 2 */
    FRAMES_OF(bad, n);
    CHECK(n == 2, "a frame out of place fails its check (the index is in it)");
    memcpy(bad, img, sizeof bad);
    memset(bad + 6 * 16, 0xFF, 16);   /* the seal erased */
    FRAMES_OF(bad, n);
    CHECK(n == 6 && !r.sealed, "no seal: all frames read, the record says it was cut");
    /* the same bytes under another seq fail: frames bind to their record */
    evrec_open(&w, 1024, 256, 10, 4);
    memcpy(bad, hal_host_store() + 1024, 16);   /* seq 10's ID, then seq 9's frames */
    memcpy(bad + 16, img + 16, 16 * 6);
    FRAMES_OF(bad, n);
    CHECK(n == 1, "frames of another record (seq) after an ID are not read");
    memset(bad, 0xFF, sizeof bad);
    CHECK(evrec_read_open(&r, bad, sizeof bad) == -1, "erased slot: no record");
    memset(bad, 0, sizeof bad);
    CHECK(evrec_read_open(&r, bad, sizeof bad) == -1, "zeroed slot: no record");
    CHECK(evrec_read_open(&r, img, 15) == -1, "fewer bytes than a frame: no record");
}

int main(void)
{
    crc_case();
    writer_case();
    reader_end_case();
    return check_done("test_evrec");
}
