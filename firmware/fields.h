/* fields.h - a struct's fields as 32-bit words, by a table.
 *
 * A field table lists members of one struct type, in the order of the words
 * they become: word i is field i. fields_put() writes the words from a
 * struct, fields_get() sets the struct's members from the words; both read
 * the same table, so a layout written by one is the layout read by the
 * other, whatever the table says (tests/firmware/test_fields.c runs them
 * over tables of its own).
 *
 * Word encodings, one word per field:
 *   FIELD_U32   uint32_t member, as is
 *   FIELD_U8    uint8_t member, zero-extended
 *   FIELD_INT   int member, as its two's-complement 32 bits
 *   FIELD_REAL  cs_real member, as the IEEE float32 bits of (float)value
 *               (a double build rounds once; a float build is exact)
 * Byte order is the caller's business (the event record stores words
 * little-endian).
 */
#ifndef FIELDS_H
#define FIELDS_H

#include <stddef.h>
#include <stdint.h>
#include "cs_real.h"

enum { FIELD_U32 = 0, FIELD_U8, FIELD_INT, FIELD_REAL };

typedef struct {
    uint16_t offset;     /* offsetof(struct, member) */
    uint8_t type;        /* FIELD_* */
    uint8_t part;        /* the caller's grouping (the event record: head or summary) */
    const char *name;    /* the member, for messages and tests */
} field_t;

/* One entry: FIELD_ENTRY(type_name, member, FIELD_x, part). */
#define FIELD_ENTRY(st, member, type, part) { (uint16_t)offsetof(st, member), (type), (part), #member }

/* words[i] = field t[first + i] of obj, for i < n. */
void fields_put(const field_t *t, uint32_t first, uint32_t n, const void *obj, uint32_t *words);

/* Field t[first + i] of obj = words[i], for i < n. */
void fields_get(const field_t *t, uint32_t first, uint32_t n, const uint32_t *words, void *obj);

/* IEEE float32 bits of x, and back. */
uint32_t field_float_bits(cs_real x);
cs_real field_bits_float(uint32_t u);

#endif
