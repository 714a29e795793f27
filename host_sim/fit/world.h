/* world.h - what the models describe, and a fit that says it does not.
 *
 * Every model kind stops a vehicle against a barrier (or another vehicle):
 * it crushes, comes to rest or rebounds, and the crush law is the car's.
 * A record outside that world is said so by the commands that fit models
 * (fit, diagnose), with the reason:
 *   - the vehicle is pushed forward: the acceleration of largest magnitude
 *     is positive on the J211 x axis (a rear impact, the struck car);
 *   - the vehicle keeps moving: its velocity never reaches zero in the
 *     record, or the pulse ends with more than FIT_MOVING_SHARE of the
 *     impact speed still forward (a small overlap or a glancing impact: the
 *     car slides past what it hit);
 *   - a deformable barrier (the test's set-up): its crush is in the
 *     record's, and no model here has the barrier's own force law;
 *   - a test that is neither into a barrier nor vehicle to vehicle.
 * A fit whose parameters rest on their search bounds did not find the
 * record in its model either: the bounds are ranges, not physics (except
 * the zero end of a stiffness or damping, on its log scale, and a physical
 * limit flagged MP_LIMIT_LO; the knots' positions, which merely merge two
 * knots there, are not counted).
 */
#ifndef WORLD_H
#define WORLD_H

#include <stddef.h>
#include "fit/fit.h"
#include "fit/pulse.h"
#include "io/record.h"

#define FIT_MOVING_SHARE 0.25   /* share of v0 still forward when the pulse is over */
#define FIT_PIN_TOL 0.002       /* share of a parameter's range (log range for MP_LOG) that is its bound */

/* 1 when pulse p of a test with set-up s (may be NULL) is outside the
 * models' world, with the reason in why ("the vehicle keeps moving: ..."),
 * else 0 (why ""). */
int fit_world(const pulse_t *p, const rec_setup_t *s, char *why, size_t n);

/* The free parameters of o's kind (o->free_mask, 0 = every non-input one)
 * that model m holds on a bound of its search box: their indices into
 * idx[max]; returns how many. */
int fit_on_bounds(const fit_opts_t *o, const model_t *m, int *idx, int max);

/* The same in words: "front_k 1e+08 (its upper bound), ..." into buf; the
 * count. */
int fit_on_bounds_text(const fit_opts_t *o, const model_t *m, char *buf, size_t n);

#endif
