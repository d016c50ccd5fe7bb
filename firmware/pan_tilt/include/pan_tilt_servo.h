/* Servo arithmetic shared by the firmware and the host tests (no AVR headers).
 *
 * Thesis §3.10.1: at 50 Hz a 1.0 ms pulse is 0°, 1.5 ms is 90°, 2.0 ms is 180°, linear between.
 * Timer1 runs at F_CPU/8 = 2 MHz, so one tick is 0.5 µs and 1° is 11.1 ticks.
 */
#ifndef PAN_TILT_SERVO_H
#define PAN_TILT_SERVO_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define PT_TICKS_PER_US 2u
#define PT_FRAME_US 20000u                                 /* 50 Hz servo frame */
#define PT_FRAME_TICKS (PT_FRAME_US * PT_TICKS_PER_US)      /* 40000, fits Timer1's 16 bits */
#define PT_PULSE_MIN_TICKS (1000u * PT_TICKS_PER_US)        /* 1.0 ms = 0° */
#define PT_FRAMES_PER_S (1000000u / PT_FRAME_US)

/* Pulse length in timer ticks for a servo angle in centidegrees (0..18000), rounded to the nearest tick. */
static inline uint16_t pt_cdeg_to_ticks(uint16_t cdeg) {
  /* 18000 cdeg span 2000 ticks, i.e. 9 cdeg per tick. */
  return (uint16_t)(PT_PULSE_MIN_TICKS + ((uint32_t)cdeg + 4u) / 9u);
}

static inline uint16_t pt_clamp_u16(uint16_t v, uint16_t lo, uint16_t hi) { return v < lo ? lo : (v > hi ? hi : v); }

/* Moves cur at most step towards goal. */
static inline uint16_t pt_slew(uint16_t cur, uint16_t goal, uint16_t step) {
  if (goal > cur) return (uint16_t)((goal - cur) > step ? cur + step : goal);
  return (uint16_t)((cur - goal) > step ? cur - step : goal);
}

/* Per-frame step for a speed limit in centidegrees per second (at least 1 so a goal is always reached). */
static inline uint16_t pt_slew_step(uint16_t cdeg_per_s) {
  uint16_t step = (uint16_t)((cdeg_per_s + PT_FRAMES_PER_S / 2u) / PT_FRAMES_PER_S);
  return step ? step : 1u;
}

#ifdef __cplusplus
}
#endif

#endif /* PAN_TILT_SERVO_H */
