/* report.c - JSON and text forms of a logger report (see report.h). */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include "cs_real.h"
#include "report.h"

typedef struct {
    char *p;
    size_t n, k;
    int bad;
} out_t;

static void put(out_t *o, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

static void put(out_t *o, const char *fmt, ...)
{
    if (o->bad) return;
    va_list ap;
    va_start(ap, fmt);
    int w = vsnprintf(o->p + o->k, o->n - o->k, fmt, ap);
    va_end(ap);
    if (w < 0 || (size_t)w >= o->n - o->k) o->bad = 1;
    else o->k += (size_t)w;
}

/* A JSON number, or null when unknown or not finite. */
static void num(out_t *o, const char *key, double v, int known)
{
    if (known && isfinite(v)) put(o, ",\"%s\":%.9g", key, v);
    else put(o, ",\"%s\":null", key);
}

static void jstr(out_t *o, const char *s)
{
    put(o, "\"");
    for (; s && *s; s++) {
        unsigned char c = (unsigned char)*s;
        if (c == '"' || c == '\\') put(o, "\\%c", c);
        else if (c < 0x20) put(o, "\\u%04x", c);
        else put(o, "%c", c);
    }
    put(o, "\"");
}

static const char *end_name(int reason)
{
    switch (reason) {
    case LOGGER_END_QUIET: return "quiet";
    case LOGGER_END_MAX_LENGTH: return "max length";
    default: return "end of data";
    }
}

/* What t = 0 and the integrals count from (logger.h, LOGGER_ORIGIN_*). */
static const char *origin_name(int origin) { return origin == LOGGER_ORIGIN_CONTACT ? "contact" : "onset"; }

static const char *origin_text(int origin)
{
    switch (origin) {
    case LOGGER_ORIGIN_CONTACT: return "contact switch";
    case LOGGER_ORIGIN_ONSET_NO_CONTACT: return "detected onset: the contact switch did not close before it";
    default: return "detected onset, no contact switch";
    }
}

static const char *no_v0_note = "impact speed unknown: crush and rebound need v0 (give --v0 KMH)";

/* {"missing":N,...}: every kind */
static void jcounts(out_t *o, const char *key, const uint32_t *count)
{
    put(o, ",\"%s\":{", key);
    for (int k = 0; k < LOGGER_FK_KINDS; k++)
        put(o, "%s\"%s\":%lu", k ? "," : "", logger_fault_name(k), (unsigned long)count[k]);
    put(o, "}");
}

/* "missing 100, spike 1": the kinds that were seen */
static void tcounts(out_t *o, const uint32_t *count)
{
    int first = 1;
    for (int k = 0; k < LOGGER_FK_KINDS; k++)
        if (count[k]) {
            put(o, "%s%s %lu", first ? "" : ", ", logger_fault_name(k), (unsigned long)count[k]);
            first = 0;
        }
}

/* What the faults did to the figures (a short clause). */
static const char *unreliable_text(int u)
{
    switch (u & (LOGGER_UNREL_ASI | LOGGER_UNREL_DV)) {
    case LOGGER_UNREL_ASI | LOGGER_UNREL_DV: return "ASI, delta-V, crush and rebound";
    case LOGGER_UNREL_ASI: return "ASI";
    case LOGGER_UNREL_DV: return "delta-V, crush and rebound";
    default: return "";
    }
}

int report_json(char *buf, size_t n, const logger_report_t *r, const report_meta_t *m)
{
    out_t o = {buf, n, 0, n == 0};
    /* ev: an event; fig: its figures are known (a record cut before its
     * summary was written has the head alone) */
    int ev = r->triggered, fig = ev && !(r->cut && !r->samples), ck = fig && r->crush_known;
    put(&o, "{\"source\":");
    jstr(&o, m->source);
    put(&o, ",\"samples\":%lu,\"rate_hz\":%.9g,\"axes\":%u,\"events\":%lu,\"triggered\":%s",
        (unsigned long)m->samples, (double)r->rate_hz, (unsigned)r->axes, (unsigned long)m->events,
        ev ? "true" : "false");
    num(&o, "trigger_time_s", r->trigger_time_s, ev);
    put(&o, ",\"origin\":");
    if (ev) jstr(&o, origin_name(r->origin)); else put(&o, "null");
    put(&o, ",\"contact_input\":%s", r->origin != LOGGER_ORIGIN_ONSET ? "true" : "false");
    num(&o, "asi", r->asi, fig);
    num(&o, "asi_time_s", r->asi_time_s, fig);
    put(&o, ",\"asi_class\":");
    if (fig) jstr(&o, r->asi_class); else put(&o, "null");
    num(&o, "delta_v_kmh", r->delta_v_kmh, fig);
    num(&o, "max_crush_m", r->max_crush_m, ck);
    num(&o, "t_max_crush_s", r->t_max_crush_s, ck);
    num(&o, "rebound_kmh", r->rebound_kmh, ck && r->separated);
    put(&o, ",\"separated\":%s", fig && r->separated ? "true" : "false");
    num(&o, "peak_g", r->peak_g, fig);
    num(&o, "t_peak_s", r->t_peak_s, fig);
    num(&o, "v0_kmh", r->v0_kmh, r->v0_kmh > 0);
    num(&o, "mass_kg", m->mass_kg, m->mass_kg > 0);
    put(&o, ",\"faults\":%lu,\"event_faults\":%lu", (unsigned long)r->faults, (unsigned long)r->event_faults);
    jcounts(&o, "fault_counts", r->fault_count);
    jcounts(&o, "event_fault_counts", r->event_fault_count);
    put(&o, ",\"unreliable\":[%s%s%s]", r->unreliable & LOGGER_UNREL_ASI ? "\"asi\"" : "",
        (r->unreliable & LOGGER_UNREL_ASI) && (r->unreliable & LOGGER_UNREL_DV) ? "," : "",
        r->unreliable & LOGGER_UNREL_DV ? "\"delta_v\"" : "");
    put(&o, ",\"all_faulty\":%s", r->all_faulty ? "true" : "false");
    if (fig)
        put(&o, ",\"zero_g\":[%.9g,%.9g,%.9g]", (double)r->offset_g[0], (double)r->offset_g[1], (double)r->offset_g[2]);
    else
        put(&o, ",\"zero_g\":null");
    put(&o, ",\"cut\":%s", r->cut ? "true" : "false");
    put(&o, ",\"end\":");
    if (fig) jstr(&o, end_name(r->end_reason)); else put(&o, "null");
    put(&o, ",\"filter\":\"CFC 180 causal\",\"filter_delay_s\":%.9g,\"stored\":%s",
        (double)r->delay_s, ev && r->stored ? "true" : "false");
    put(&o, ",\"predictions\":[");
    for (int i = 0; i < r->n_pred && i < PREDICT_MAX; i++) {
        const predict_result_t *p = &r->pred[i];
        put(&o, "%s{\"at_s\":%.9g,\"max_crush_m\":%.9g,\"t_max_crush_s\":%.9g,\"asi\":%.9g}", i ? "," : "",
            (double)p->at_s, (double)p->max_crush_m, (double)p->t_max_crush_s, (double)p->asi);
    }
    put(&o, "],\"predictions_made\":%lu,\"prediction_latest\":", (unsigned long)r->n_forecasts);
    if (r->n_forecasts) {
        const predict_result_t *p = &r->pred_latest;
        put(&o, "{\"at_s\":%.9g,\"max_crush_m\":%.9g,\"t_max_crush_s\":%.9g,\"asi\":%.9g}",
            (double)p->at_s, (double)p->max_crush_m, (double)p->t_max_crush_s, (double)p->asi);
    } else {
        put(&o, "null");
    }
    if (r->all_faulty) {
        put(&o, ",\"note\":");
        jstr(&o, "no usable data: every sample was faulty");
    } else if (ev && !fig) {
        put(&o, ",\"note\":");
        jstr(&o, "the power failed before the event's figures were written: the record holds its head and pulse");
    } else if (ev && !r->crush_known) {
        put(&o, ",\"note\":");
        jstr(&o, no_v0_note);
    }
    put(&o, "}\n");
    return o.bad ? -1 : (int)o.k;
}

int report_text(char *buf, size_t n, const logger_report_t *r, const report_meta_t *m)
{
    out_t o = {buf, n, 0, n == 0};
    double fs = (double)r->rate_hz;
    put(&o, "Crash pulse report (logger core, %s, CFC 180 causal filter)\n", CS_REAL_NAME);
    if (m->source && *m->source) put(&o, "  recording      %s\n", m->source);
    put(&o, "  samples        %lu at %.0f Hz, %u axis%s, from t = %+.4f s\n", (unsigned long)m->samples, fs,
        (unsigned)r->axes, r->axes == 1 ? "" : "es", m->t0_s);
    if (r->v0_kmh > 0) {
        put(&o, "  impact speed   %.2f km/h", (double)r->v0_kmh);
        if (m->mass_kg > 0) {
            double v = (double)r->v0_kmh / CS_KMH_PER_MS;
            put(&o, ", test mass %.0f kg, energy %.1f kJ", m->mass_kg, 0.5 * m->mass_kg * v * v / 1000.0);
        }
        put(&o, "\n");
    } else {
        put(&o, "  impact speed   unknown\n");
    }
    if (r->all_faulty) {
        put(&o, "\n  No usable data: every one of the %lu samples was faulty (", (unsigned long)m->samples);
        tcounts(&o, r->fault_count);
        put(&o, ").\n");
        return o.bad ? -1 : (int)o.k;
    }
    if (!r->triggered) {
        put(&o, "\n  No impact detected: the x axis never passed the trigger level.\n");
        put(&o, "  faults         %lu samples flagged", (unsigned long)r->faults);
        if (r->faults) {
            put(&o, " (");
            tcounts(&o, r->fault_count);
            put(&o, ")");
        }
        put(&o, "\n");
        return o.bad ? -1 : (int)o.k;
    }
    /* the trigger's sample on the raw axis: its index less the filter delay */
    double t_trigger = m->t0_s + (double)r->trigger_index / fs - (double)r->delay_s;
    put(&o, "\nEvent %lu of %lu: first contact at t = %+.4f s (%s; trigger fired %.1f ms later)\n",
        (unsigned long)r->seq, (unsigned long)m->events, (double)r->trigger_time_s, origin_text(r->origin),
        1e3 * (t_trigger - (double)r->trigger_time_s));
    if (r->cut && !r->samples) {
        put(&o, "  record         cut: the power failed before its figures were written; it holds the head\n"
                "                 and %lu pulse samples at %.0f Hz\n",
            (unsigned long)r->pulse_n, fs / (double)(r->pulse_decim ? r->pulse_decim : 1));
        return o.bad ? -1 : (int)o.k;
    }
    put(&o, "  closed by      %s, %.1f ms after the trigger\n",
        r->end_reason == LOGGER_END_QUIET ? "quiet signal" :
        r->end_reason == LOGGER_END_MAX_LENGTH ? "maximum event length" : "end of recording",
        1e3 * (double)r->event_samples / fs);
    put(&o, "\nSeverity\n");
    put(&o, "  ASI            %.3f  class %s (EN 1317-2: A <= 1.0, B <= 1.4, C <= 1.9)\n",
        (double)r->asi, r->asi_class);
    put(&o, "                 50 ms window from t = %+.4f s\n", (double)r->asi_time_s);
    put(&o, "  delta-V        %.2f km/h%s\n", (double)r->delta_v_kmh,
        r->separated ? " (at separation)" : " (at the end of the event)");
    if (r->crush_known) {
        put(&o, "  max crush      %.3f m at t = %+.4f s\n", (double)r->max_crush_m, (double)r->t_max_crush_s);
        if (r->separated) put(&o, "  rebound        %.2f km/h\n", (double)r->rebound_kmh);
        else put(&o, "  rebound        not seen (no separation within the event)\n");
    } else {
        put(&o, "  max crush      unknown: no impact speed (give --v0 KMH)\n");
    }
    put(&o, "  peak           %.1f g at t = %+.4f s (x, CFC 180)\n", (double)r->peak_g, (double)r->t_peak_s);
    put(&o, "\nData quality\n");
    put(&o, "  faults         %lu samples flagged (%lu in the event)\n", (unsigned long)r->faults,
        (unsigned long)r->event_faults);
    if (r->event_fault_kinds) {
        put(&o, "  in the event   ");
        tcounts(&o, r->event_fault_count);
        put(&o, "\n");
    }
    if (r->unreliable)
        put(&o, "  UNRELIABLE     %s: faults from first contact to the close (filled, replaced or kept)\n",
            unreliable_text(r->unreliable));
    if (r->event_fault_kinds & LOGGER_FAULT_OFFSET)
        put(&o, "  zero level     x %+.2f g (removed), y %+.2f g, z %+.2f g at the trigger\n", (double)r->offset_g[0],
            (double)r->offset_g[1], (double)r->offset_g[2]);
    if (r->cut) put(&o, "  record         cut: the power failed while it was written; what it holds is shown\n");
    put(&o, "  event record   %s", r->stored ? "stored" : "NOT stored");
    if (r->stored)
        put(&o, ", summary + %lu pulse samples at %.0f Hz", (unsigned long)r->pulse_n,
            fs / (double)(r->pulse_decim ? r->pulse_decim : 1));
    put(&o, "\n");
    put(&o, "  times          on the recording's axis, filter delay %.2f ms removed\n", 1e3 * (double)r->delay_s);
    for (int i = 0; i < r->n_pred && i < PREDICT_MAX; i++) {
        const predict_result_t *p = &r->pred[i];
        if (i == 0) put(&o, "\nPredictions (made during the crash)\n");
        put(&o, "  at %4.0f ms     crush %.3f m at %+.4f s, ASI %.3f\n", 1e3 * (double)p->at_s,
            (double)p->max_crush_m, (double)p->t_max_crush_s, (double)p->asi);
    }
    if (r->n_forecasts) {
        const predict_result_t *p = &r->pred_latest;
        if (r->n_pred == 0) put(&o, "\nPredictions (made during the crash)\n");
        put(&o, "  latest %4.0f ms crush %.3f m at %+.4f s, ASI %.3f (%lu forecasts, every %.0f ms)\n",
            1e3 * (double)p->at_s, (double)p->max_crush_m, (double)p->t_max_crush_s, (double)p->asi,
            (unsigned long)r->n_forecasts, 1e3 * PREDICT_EVERY_S);
    }
    return o.bad ? -1 : (int)o.k;
}
