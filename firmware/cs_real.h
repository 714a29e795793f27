/* cs_real.h - the core's number type.
 *
 * The firmware core is written once against cs_real. The target builds it in
 * float (the Cortex-M4F FPU is single precision); the host analysis (fitting,
 * diagnosis) builds the very same sources with -DCS_REAL_DOUBLE. The host also
 * builds a float variant (build/crashsim-f32) that is bit-identical to the
 * target when both use -ffp-contract=off.
 */
#ifndef CS_REAL_H
#define CS_REAL_H

#ifdef CS_REAL_DOUBLE
typedef double cs_real;
#define CS_REAL_NAME "double"
#else
typedef float cs_real;
#define CS_REAL_NAME "float"
#endif

#define CS_G 9.80665 /* standard gravity, m/s^2 (SAE J211 / EN 1317 "g") */
#define CS_KMH_PER_MS 3.6 /* km/h in one m/s: v_kmh = v_ms * CS_KMH_PER_MS */

#endif
