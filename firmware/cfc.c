/* cfc.c - SAE J211-1 / ISO 6487 CFC filter section and its causal cascade. */
#include "cfc.h"
#include "cs_math.h"

int cfc_design(cfc_coef_t *c, int cfc, double fs_hz, int variant)
{
    if (cfc != 60 && cfc != 180 && cfc != 600 && cfc != 1000)
        return -1;
    if (!(fs_hz >= 10.0 * cfc) || !(fs_hz < 1e9))
        return -1;
    /* SAE J211-1: wd = 2 pi CFC 2.0775; ISO 6487: 2 pi (CFC/0.6) 1.25. */
    double wd;
    if (variant == CFC_SAE)
        wd = 2.0 * CS_PI * cfc * 2.0775;
    else if (variant == CFC_ISO6487)
        wd = 2.0 * CS_PI * (cfc / 0.6) * 1.25;
    else
        return -1;
    double wa = cs_tan(wd / (2.0 * fs_hz));
    double wa2 = wa * wa;
    double d = 1.0 + CS_SQRT2 * wa + wa2;
    double a0 = wa2 / d;
    c->a0 = (cs_real)a0;
    c->a1 = (cs_real)(2.0 * a0);
    c->a2 = (cs_real)a0;
    c->b1 = (cs_real)(-2.0 * (wa2 - 1.0) / d);
    c->b2 = (cs_real)((-1.0 + CS_SQRT2 * wa - wa2) / d);
    return 0;
}

/* The numerator as in cfc_step (a1 = 2 a0 = 2 a2). */
cs_real cfc_biquad_step(cfc_biquad_t *s, const cfc_coef_t *c, cs_real x)
{
    cs_real y = c->a0 * ((x + s->x2) + (s->x1 + s->x1)) + c->b1 * s->y1 + c->b2 * s->y2;
    s->x2 = s->x1;
    s->x1 = x;
    s->y2 = s->y1;
    s->y1 = y;
    return y;
}

void cfc_init(cfc_t *f, const cfc_coef_t *c, cs_real x0)
{
    /* Steady state of the stored (rounded) coefficients, so that a constant
     * input x0 continues without a transient: each section's output is
     * g x0 with g its DC gain, and the states are what the recursion of
     * cfc_cascade holds then. */
    cs_real g = (c->a0 + c->a1 + c->a2) / ((cs_real)1 - c->b1 - c->b2);
    cs_real w = x0 * g, y = w * g;
    cs_real ax = c->a0 * x0, aw = c->a0 * w;
    f->c = *c;
    f->z[1] = ax + c->b2 * w;
    f->z[0] = (ax + ax) + c->b1 * w + f->z[1];
    f->z[3] = aw + c->b2 * y;
    f->z[2] = (aw + aw) + c->b1 * y + f->z[3];
}

void cfc_bank_init(cfc_bank_t *b, const cfc_coef_t *c, cs_real x0)
{
    cfc_t f;
    cfc_init(&f, c, x0);
    b->c = *c;
    for (int i = 0; i < CS_AXES; i++)
        for (int j = 0; j < 4; j++)
            b->z[i][j] = f.z[j];
}

void cfc_bank_start(cfc_bank_t *b, int ch, cs_real x0)
{
    cfc_t f;
    cfc_init(&f, &b->c, x0);
    for (int j = 0; j < 4; j++)
        b->z[ch][j] = f.z[j];
}

double cfc_l1_gain(const cfc_coef_t *c)
{
    /* the impulse response through cfc_cascade, until what is left in the
     * states is below 1e-6 of the sum (a few hundred samples at 10 kHz) */
    cs_real z[4] = {0, 0, 0, 0}, sum = 0, x = 1;
    for (int k = 0; k < 65536; k++, x = 0) {
        if (k > 8 && cs_fabs(z[0]) + cs_fabs(z[2]) < (cs_real)1e-6 * sum) break;
        sum += cs_fabs(cfc_cascade(c->a0, c->b1, c->b2, x, z));
    }
    return (double)sum;
}

double cfc_delay_s(const cfc_coef_t *c, double fs_hz)
{
    /* Group delay at w = 0 of N(z)/D(z): sum(k n_k)/sum(n_k) - sum(k d_k)/sum(d_k),
     * with N = a0 + a1 z^-1 + a2 z^-2 and D = 1 - b1 z^-1 - b2 z^-2; the
     * cascade doubles it. */
    double a0 = c->a0, a1 = c->a1, a2 = c->a2, b1 = c->b1, b2 = c->b2;
    double tn = (a1 + 2.0 * a2) / (a0 + a1 + a2);
    double td = (-b1 - 2.0 * b2) / (1.0 - b1 - b2);
    return 2.0 * (tn - td) / fs_hz;
}
