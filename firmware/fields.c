/* fields.c - struct fields to words and back, by a table (see fields.h). */
#include "fields.h"

uint32_t field_float_bits(cs_real x)
{
    union { float f; uint32_t u; } v;
    v.f = (float)x;
    return v.u;
}

cs_real field_bits_float(uint32_t u)
{
    union { float f; uint32_t u; } v;
    v.u = u;
    return (cs_real)v.f;
}

void fields_put(const field_t *t, uint32_t first, uint32_t n, const void *obj, uint32_t *words)
{
    const unsigned char *base = obj;
    for (uint32_t i = 0; i < n; i++) {
        const field_t *f = &t[first + i];
        const void *m = base + f->offset;
        switch (f->type) {
        case FIELD_U32: words[i] = *(const uint32_t *)m; break;
        case FIELD_U8: words[i] = *(const uint8_t *)m; break;
        case FIELD_INT: words[i] = (uint32_t)*(const int *)m; break;
        default: words[i] = field_float_bits(*(const cs_real *)m); break;
        }
    }
}

void fields_get(const field_t *t, uint32_t first, uint32_t n, const uint32_t *words, void *obj)
{
    unsigned char *base = obj;
    for (uint32_t i = 0; i < n; i++) {
        const field_t *f = &t[first + i];
        void *m = base + f->offset;
        uint32_t w = words[i];
        switch (f->type) {
        case FIELD_U32: *(uint32_t *)m = w; break;
        case FIELD_U8: *(uint8_t *)m = (uint8_t)w; break;
        case FIELD_INT: *(int *)m = (int)w; break;
        default: *(cs_real *)m = field_bits_float(w); break;
        }
    }
}
