/* criteria.h - the pulse and dummy criteria quoted beside delta-V and ASI
 * (firmware/REFERENCE.md §12).
 *
 *   OLC   Occupant Load Criterion (Euro NCAP MPDB): a virtual occupant
 *         leaves with the vehicle's initial speed v0 and flies free until it
 *         has moved 65 mm relative to the vehicle (time t1); an ideal
 *         restraint then decelerates it at a constant rate, the OLC, such
 *         that it has the vehicle's speed again (time t2) after 235 mm more
 *         of relative travel (300 mm in all). Input: the vehicle's speed
 *         from its CFC 180 x acceleration.
 *   HIC   Head Injury Criterion (FMVSS 208 S6.2, ECE R94): the largest
 *         (t2 - t1) [mean of a over t1..t2]^2.5 over windows up to 15 ms
 *         (HIC15) or 36 ms (HIC36); a the resultant head acceleration in g
 *         at CFC 1000, t in s.
 *   3 ms  the clip (FMVSS 208 S6.2: chest resultant at CFC 180): the level
 *         the acceleration exceeds for 3 ms in all (cumulative), and the
 *         level it holds for 3 ms without a break (continuous).
 *
 * Samples are on a fixed grid, t_i = i dt from the first; between samples
 * the signals are taken linear (trapezoid integrals, interpolated crossing
 * times), so the figures converge to the closed forms as dt falls.
 */
#ifndef CRITERIA_H
#define CRITERIA_H

#include <stddef.h>

#define OLC_FREE_M 0.065      /* free flight, relative to the vehicle */
#define OLC_RESTRAINED_M 0.235 /* restrained travel after it */

/* OLC of vehicle speed v[0..n) (m/s, v[0] the impact speed, t = 0 at v[0]):
 * the deceleration in m/s^2 and the times t1, t2 (s after v[0]). Returns 0,
 * or -1 when the record ends before the occupant has flown free 65 mm (1)
 * or before the restrained phase ends (2): *why says which. */
int olc_compute(const double *v_ms, size_t n, double dt_s, double *olc_ms2, double *t1_s, double *t2_s, int *why);

/* HIC of a[0..n) (g, >= 0) over windows of at most tmax_s: the value and
 * its window (s from a[0]). Returns 0, or -1 when n < 2. */
int hic_compute(const double *a_g, size_t n, double dt_s, double tmax_s, double *hic, double *t1_s, double *t2_s);

/* The level a[0..n) (g) exceeds for dur_s in all (cumulative) and without
 * a break (continuous). Returns 0, or -1 when the record is shorter than dur_s. */
int clip_compute(const double *a_g, size_t n, double dt_s, double dur_s, double *cumulative_g, double *continuous_g);

#endif
