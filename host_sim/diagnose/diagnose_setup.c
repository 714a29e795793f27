/* diagnose_setup.c - the test's set-up and the models' world in the
 * diagnosis (diagnose.h: diag_vtv_record, diag_world, diag_note_validation). */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "diagnose/diagnose.h"

int diag_vtv_record(record_t *r, double *mass_kg, double *v0_kmh, char *note, size_t n)
{
    const rec_setup_t *s = &r->setup;
    note[0] = 0;
    if (s->test != REC_TEST_VEHICLE || !(s->other_kg > 0) || !(*mass_kg > 0) || !r->ch[REC_AX]) return 0;
    double m1 = *mass_kg, m2 = s->other_kg, me = m1 * m2 / (m1 + m2), gain = (m1 + m2) / m2;
    double closing = *v0_kmh + s->other_kmh;
    for (size_t i = 0; i < r->n; i++) r->ch[REC_AX][i] *= gain;
    snprintf(note, n, "vehicle to vehicle: the base is the effective-mass model (bullet %.6g kg, the other %.6g kg: "
             "Me %.5g kg, the approach at %.4g km/h closing, its deceleration %.4g times the bullet's)", m1, m2, me,
             closing, gain);
    *mass_kg = me;
    *v0_kmh = closing;
    return 1;
}

void diag_explain_first(diag_result_t *r, const char *text)
{
    char old[sizeof r->explanation];
    size_t k = strlen(text);
    memcpy(old, r->explanation, sizeof old);
    if (k > sizeof r->explanation - 3) k = sizeof r->explanation - 3;
    memcpy(r->explanation, text, k);
    if (*old) r->explanation[k++] = ';', r->explanation[k++] = ' ';
    size_t room = sizeof r->explanation - 1 - k, l = strnlen(old, sizeof old);
    memcpy(r->explanation + k, old, l < room ? l : room);
    r->explanation[k + (l < room ? l : room)] = 0;
}

void diag_world(diag_result_t *r, const diag_pulse_t *p, const char *why)
{
    char text[sizeof r->explanation];
    int worse_v = r->after.rmse_vel_kmh > r->before.rmse_vel_kmh, worse_x = r->after.rmse_disp_cm > r->before.rmse_disp_cm;
    if (r->best >= 0 && (worse_v || worse_x)) {
        snprintf(text, sizeof text,
                 "%s fits the acceleration better (%.3f g -> %.3f g) but the %s%s%s worse (%.3f -> %.3f km/h, %.3f -> "
                 "%.3f cm), and the record is outside the models' world, so no effect is named", r->finding,
                 r->before.rmse_accel_g, r->after.rmse_accel_g, worse_v ? "velocity" : "", worse_v && worse_x ? " and " : "",
                 worse_x ? "crush" : "", r->before.rmse_vel_kmh, r->after.rmse_vel_kmh, r->before.rmse_disp_cm,
                 r->after.rmse_disp_cm);
        r->best = -1;
        r->complete = 0;
        r->finding = "unexplained";
        r->augmented = r->base;
        r->after = r->before;
        r->rebound_after_kmh = r->rebound_before_kmh;
        size_t n = sizeof(double) * p->n;
        memcpy(r->sim_aug.a_g, r->sim_base.a_g, n);
        memcpy(r->sim_aug.v_ms, r->sim_base.v_ms, n);
        memcpy(r->sim_aug.x_m, r->sim_base.x_m, n);
        snprintf(r->explanation, sizeof r->explanation, "%s", text);
    }
    snprintf(text, sizeof text, "outside the models' world: %s", why);
    diag_explain_first(r, text);
}

void diag_note_validation(diag_result_t *r, const char *channel, double c_aug, double c_base)
{
    if (r->best < 0 || !(c_aug > c_base)) return;
    size_t o = strlen(r->explanation);
    snprintf(r->explanation + o, sizeof r->explanation - o,
             "; but it predicts %s, which the fit did not see, worse than the base (Sprague-Geers C %.3g%% against "
             "%.3g%%)", channel, 100 * c_aug, 100 * c_base);
}
