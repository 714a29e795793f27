/* channels.h - the channels `crashsim fit` and `crashsim diagnose` take
 * beyond one vehicle channel: several vehicle channels at once, an engine
 * channel, and the channels that validate a fitted model.
 *
 *   --channel A,B,...   several vehicle x channels of one test (same time
 *                       base): the vehicle's channel is their mean, one
 *                       compartment seen by several sensors
 *   --engine SEL        the engine's acceleration (vehicle x): the channel of
 *                       the model's mass "engine" (front_load_path)
 *   --validate SEL,...  channels the fit does not see, predicted by the
 *                       fitted model (fit/validate.h): `barrier` is the sum
 *                       of every barrier force channel in x (object 0,
 *                       failed ones left out and named); a selector naming
 *                       forces sums them, accelerations average them; an
 *                       engine channel (location ENGN, ISO ENGI) is the
 *                       model's engine, any other the vehicle's body
 */
#ifndef CLI_CHANNELS_H
#define CLI_CHANNELS_H

#include "fit/validate.h"
#include "io/record.h"
#include "models/model.h"

/* Read the vehicle channel(s) o->channel names (a comma list: their mean).
 * Warnings and errors go to stderr as cli_read's. 0 or -1. */
int cli_read_vehicle(const char *cmd, record_t *r, const char *path, const rec_opts_t *o);

#define CLI_MAX_VALIDATE 8

typedef struct {
    int n;
    val_chan_t ch[CLI_MAX_VALIDATE];
} cli_val_t;

/* The validation channels of `list` (comma separated, may be NULL: none)
 * from the test at path, on pulse p's window. 0 or -1 (printed). */
int cli_val_read(const char *cmd, cli_val_t *v, const char *path, const char *list, const pulse_t *p);
void cli_val_free(cli_val_t *v);

/* Predict every channel with m (f[i]) and, when base is not NULL, with
 * base (fb[i]); pred[i], when not NULL, gets m's curve (p->n samples,
 * allocated; free each). 0 or -1. */
int cli_val_run(const cli_val_t *v, const model_t *m, const model_t *base, int substeps, val_fig_t *f, val_fig_t *fb,
                double **pred);

/* The figures: text lines (each channel, the model's then the base's), or
 * the JSON member `"validation": [...]` (with a leading ", "). */
void cli_val_print_text(const cli_val_t *v, const val_fig_t *f, const val_fig_t *fb, const char *model_label);
void cli_val_print_json(const cli_val_t *v, const val_fig_t *f, const val_fig_t *fb);

#endif
