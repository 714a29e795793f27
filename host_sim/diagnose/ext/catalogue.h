/* catalogue.h - the diagnosis catalogue's one list: one line per extension.
 *
 * X(NAME) is the file diagnose/ext/ext_NAME.c, which defines the model kind
 * `model_NAME` (named "NAME": the finding and the model file's `model =`)
 * and its descriptor `ext_NAME` (diagnose/ext.h). The diagnosis tries them
 * in this order, and the model-kind registry lists them after the base
 * kinds (models/model.h, model_catalogue_kind). Adding an extension is its
 * file and its line here (diagnose/ext/README.md).
 */
#ifndef EXT_CATALOGUE_H
#define EXT_CATALOGUE_H

#define EXT_CATALOGUE(X)          \
    X(unloading_hysteresis)       \
    X(secondary_mass_impact)      \
    X(sensor_offset)              \
    X(barrier_compliance)         \
    X(compartment_compliance)     \
    X(braking_friction)           \
    X(restraint_slack)  /* two channels: only with --occupant */ \
    X(front_load_path)  /* two channels: fitted with an engine channel (crashsim fit --engine) */

#endif
