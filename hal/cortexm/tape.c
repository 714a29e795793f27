/* tape.c - byte layout of the bench tape (tape.h), shared by the host tool
 * that writes it and the target HAL that reads it. */
#include <string.h>
#include "tape.h"

void tape_put_u32(uint8_t *p, uint32_t v)
{
    p[0] = (uint8_t)v; p[1] = (uint8_t)(v >> 8); p[2] = (uint8_t)(v >> 16); p[3] = (uint8_t)(v >> 24);
}

uint32_t tape_get_u32(const uint8_t *p)
{
    return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24;
}

void tape_put_f32(uint8_t *p, float v)
{
    uint32_t u;
    memcpy(&u, &v, 4);
    tape_put_u32(p, u);
}

float tape_get_f32(const uint8_t *p)
{
    uint32_t u = tape_get_u32(p);
    float f;
    memcpy(&f, &u, 4);
    return f;
}

static uint8_t *put_pwl(uint8_t *p, const lpm_pwl_t *c)
{
    for (int i = 0; i < 4; i++, p += 4) tape_put_f32(p, (float)c->at[i]);
    for (int i = 0; i < 4; i++, p += 4) tape_put_f32(p, (float)c->val[i]);
    return p;
}

static const uint8_t *get_pwl(const uint8_t *p, lpm_pwl_t *c)
{
    for (int i = 0; i < 4; i++, p += 4) c->at[i] = tape_get_f32(p);
    for (int i = 0; i < 4; i++, p += 4) c->val[i] = tape_get_f32(p);
    return p;
}

void tape_put_model(uint8_t out[TAPE_MODEL_BYTES], const lpm_model_t *m)
{
    uint8_t *p = out;
    memset(out, 0, TAPE_MODEL_BYTES);
    p[0] = m->n_mass; p[1] = m->n_elem; p += 4;
    for (int i = 0; i < LPM_MAX_MASS; i++, p += 4) tape_put_f32(p, (float)m->mass_kg[i]);
    for (int i = 0; i < LPM_MAX_ELEM; i++) {
        const lpm_elem_t *e = &m->elem[i];
        p[0] = (uint8_t)e->a; p[1] = (uint8_t)e->b; p[2] = e->law; p[3] = e->flags; p += 4;
        tape_put_f32(p, (float)e->gap); p += 4;
        p = put_pwl(p, &e->k);
        p = put_pwl(p, &e->c);
        tape_put_f32(p, (float)e->unload_ratio); p += 4;
        tape_put_f32(p, (float)e->friction_n); p += 4;
    }
}

int tape_get_model(const uint8_t in[TAPE_MODEL_BYTES], lpm_model_t *m)
{
    const uint8_t *p = in;
    memset(m, 0, sizeof *m);
    if (p[0] > LPM_MAX_MASS || p[1] > LPM_MAX_ELEM) return -1;
    m->n_mass = p[0]; m->n_elem = p[1]; p += 4;
    for (int i = 0; i < LPM_MAX_MASS; i++, p += 4) m->mass_kg[i] = tape_get_f32(p);
    for (int i = 0; i < LPM_MAX_ELEM; i++) {
        lpm_elem_t *e = &m->elem[i];
        e->a = (int8_t)p[0]; e->b = (int8_t)p[1]; e->law = p[2]; e->flags = p[3]; p += 4;
        e->gap = tape_get_f32(p); p += 4;
        p = get_pwl(p, &e->k);
        p = get_pwl(p, &e->c);
        e->unload_ratio = tape_get_f32(p); p += 4;
        e->friction_n = tape_get_f32(p); p += 4;
    }
    return 0;
}
