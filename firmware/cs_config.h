/* cs_config.h - compile-time capacities of the core (fixed memory, no heap).
 *
 * Every buffer in the core is sized from these. The target build keeps the
 * defaults (a 10 kHz, 3-axis logger); the host build raises CS_MAX_RATE_HZ so
 * that recordings up to 50 kHz replay. Capacity never changes a result, only
 * which rates fit.
 */
#ifndef CS_CONFIG_H
#define CS_CONFIG_H

#ifndef CS_MAX_RATE_HZ
#define CS_MAX_RATE_HZ 10000   /* highest sampling rate the buffers hold */
#endif
#define CS_AXES 3              /* x, y, z */

#endif
