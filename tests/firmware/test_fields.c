/* test_fields - struct fields as words by a table (firmware/fields.h), and the
 * event record's table (LOGGER_REC_FIELDS in firmware/logger.h).
 *
 * References: IEEE float32 bit patterns derived by hand (1.5 = 0x3FC00000,
 * -2 = 0xC0000000, 0.1f = 0x3DCCCCCD), two's complement of small ints, and
 * the members' own sizes (sizeof, expanded from the same X-macro list the
 * logger's table is made of). The writer and the reader are one generic pair
 * over a table: runs over tables of this test's own (reordered, cut) show
 * that both follow whatever the table says.
 */
#include <string.h>
#include "check.h"
#include "fields.h"
#include "logger.h"

typedef struct {
    uint32_t a;
    uint8_t b;
    int c;
    cs_real d, e;
} demo_t;

static const field_t demo[] = {
    FIELD_ENTRY(demo_t, a, FIELD_U32, 0), FIELD_ENTRY(demo_t, b, FIELD_U8, 0),
    FIELD_ENTRY(demo_t, c, FIELD_INT, 0), FIELD_ENTRY(demo_t, d, FIELD_REAL, 0),
    FIELD_ENTRY(demo_t, e, FIELD_REAL, 1),
};
/* the same fields in another order */
static const field_t demo_shuffled[] = {
    FIELD_ENTRY(demo_t, e, FIELD_REAL, 0), FIELD_ENTRY(demo_t, a, FIELD_U32, 0),
    FIELD_ENTRY(demo_t, d, FIELD_REAL, 0), FIELD_ENTRY(demo_t, c, FIELD_INT, 0),
    FIELD_ENTRY(demo_t, b, FIELD_U8, 0),
};

static int demo_equal(const demo_t *x, const demo_t *y)
{
    return x->a == y->a && x->b == y->b && x->c == y->c && x->d == y->d && x->e == y->e;
}

/* The encodings, against hand-derived words. */
static void encodings_case(void)
{
    demo_t v = {0xDEADBEEFu, 200, -5, (cs_real)1.5, (cs_real)-2.0}, back;
    uint32_t w[5];
    fields_put(demo, 0, 5, &v, w);
    CHECK(w[0] == 0xDEADBEEFu, "U32 as is: %#x", w[0]);
    CHECK(w[1] == 200u, "U8 zero-extended: %u", w[1]);
    CHECK(w[2] == 0xFFFFFFFBu, "INT -5 as two's complement: %#x", w[2]);
    CHECK(w[3] == 0x3FC00000u && w[4] == 0xC0000000u, "REAL 1.5, -2 as float32: %#x %#x", w[3], w[4]);
    CHECK(field_float_bits((cs_real)0.1) == 0x3DCCCCCDu, "0.1 rounds to float32 0x3DCCCCCD: %#x",
          field_float_bits((cs_real)0.1));
    memset(&back, 0, sizeof back);
    fields_get(demo, 0, 5, w, &back);
    CHECK(demo_equal(&v, &back), "demo struct round trip");
}

/* A changed table: the writer and the reader both follow it. */
static void changed_table_case(void)
{
    demo_t v = {7, 9, 11, (cs_real)0.25, (cs_real)-0.5}, back;
    uint32_t w[5];
    fields_put(demo_shuffled, 0, 5, &v, w);
    CHECK(w[0] == 0xBF000000u && w[1] == 7 && w[2] == 0x3E800000u && w[3] == 11 && w[4] == 9,
          "reordered table: the words follow its order (%#x %u %#x %u %u)", w[0], w[1], w[2], w[3], w[4]);
    memset(&back, 0, sizeof back);
    fields_get(demo_shuffled, 0, 5, w, &back);
    CHECK(demo_equal(&v, &back), "reordered table: the reader follows it too");
    /* words written by one table and read by another come out wrong: the
     * check above can fail */
    memset(&back, 0, sizeof back);
    fields_get(demo, 0, 5, w, &back);
    CHECK(!demo_equal(&v, &back), "reading with another table's layout does not give the struct back");
    /* a part of a table: only its fields are touched */
    memset(&back, 0, sizeof back);
    fields_put(demo, 1, 2, &v, w);
    fields_get(demo, 1, 2, w, &back);
    CHECK(back.a == 0 && back.b == 9 && back.c == 11 && back.d == 0 && back.e == 0,
          "fields 1..2 only: b and c set, the others untouched");
}

static size_t type_size(int t)
{
    return t == FIELD_U32 ? sizeof(uint32_t) : t == FIELD_U8 ? sizeof(uint8_t) : t == FIELD_INT ? sizeof(int)
                                                                                                 : sizeof(cs_real);
}

/* The logger's table: each entry's encoding fits its member, no member is
 * listed twice, HEAD before SUMMARY, and every field of a report survives a
 * round trip. */
static void logger_table_case(void)
{
    static const logger_report_t proto;
    int i = 0, sizes_ok = 1;
#define SIZE_OF_(member, enc, grp) \
    sizes_ok &= sizeof proto.member == type_size(enc) && logger_rec_fields[i].type == (enc) && \
                logger_rec_fields[i].part == (grp);                                               \
    i++;
    LOGGER_REC_FIELDS(SIZE_OF_)
#undef SIZE_OF_
    CHECK(i == LOGGER_REC_FIELDS_N && sizes_ok, "every table entry's encoding is its member's size (%d entries)", i);
    int dup = 0, order = 1;
    for (int a = 0; a < LOGGER_REC_FIELDS_N; a++) {
        for (int b = a + 1; b < LOGGER_REC_FIELDS_N; b++)
            dup |= logger_rec_fields[a].offset == logger_rec_fields[b].offset;
        if (a && logger_rec_fields[a].part < logger_rec_fields[a - 1].part) order = 0;
    }
    CHECK(!dup, "no member listed twice");
    CHECK(order, "HEAD fields come before SUMMARY fields");

    logger_report_t r, back;
    memset(&r, 0, sizeof r);
    for (int k = 0; k < LOGGER_REC_FIELDS_N; k++) {
        const field_t *f = &logger_rec_fields[k];
        void *m = (unsigned char *)&r + f->offset;
        switch (f->type) {
        case FIELD_U32: *(uint32_t *)m = 0x01010101u * (uint32_t)(k + 1); break;
        case FIELD_U8: *(uint8_t *)m = (uint8_t)(k + 1); break;
        case FIELD_INT: *(int *)m = -(k + 1); break;
        default: *(cs_real *)m = (cs_real)(0.125 * (k + 1)); break;   /* exact in float32 */
        }
    }
    static uint32_t w[LOGGER_REC_FIELDS_N];
    fields_put(logger_rec_fields, 0, LOGGER_REC_FIELDS_N, &r, w);
    memset(&back, 0, sizeof back);
    fields_get(logger_rec_fields, 0, LOGGER_REC_FIELDS_N, w, &back);
    int bad = -1;
    for (int k = 0; k < LOGGER_REC_FIELDS_N && bad < 0; k++) {
        const field_t *f = &logger_rec_fields[k];
        if (memcmp((unsigned char *)&r + f->offset, (unsigned char *)&back + f->offset, type_size(f->type))) bad = k;
    }
    CHECK(bad < 0, "every record field round-trips (first bad: %s)", bad < 0 ? "-" : logger_rec_fields[bad].name);

    /* the same generic writer and reader over a changed copy of the table
     * (reversed): the words move, the fields still come back */
    static field_t rev[LOGGER_REC_FIELDS_N];
    for (int k = 0; k < LOGGER_REC_FIELDS_N; k++) rev[k] = logger_rec_fields[LOGGER_REC_FIELDS_N - 1 - k];
    static uint32_t wr[LOGGER_REC_FIELDS_N];
    fields_put(rev, 0, LOGGER_REC_FIELDS_N, &r, wr);
    CHECK(wr[0] == w[LOGGER_REC_FIELDS_N - 1] && wr[LOGGER_REC_FIELDS_N - 1] == w[0],
          "reversed table: the first word is the last field");
    memset(&back, 0, sizeof back);
    fields_get(rev, 0, LOGGER_REC_FIELDS_N, wr, &back);
    CHECK(back.asi == r.asi && back.seq == 0 && back.samples == r.samples && back.pred_latest.asi == r.pred_latest.asi,
          "reversed table: the reader follows the writer");
}

int main(void)
{
    encodings_case();
    changed_table_case();
    logger_table_case();
    return check_done("test_fields");
}
