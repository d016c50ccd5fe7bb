/* Pan/tilt servo controller for the IANA camera head: Arduino Uno (ATmega328P, 16 MHz).
 *
 * Servos: pan on Uno pin 10 (PB2), tilt on pin 11 (PB3). Both pulses start together at the top
 * of each 20 ms Timer1 frame and end in Timer1 compare-B interrupts. The pins are toggled in
 * software rather than by the timer's OC outputs because pin 11 is not a Timer1 output, and
 * because the AVR simulator used for the tests only shows pin changes made by code.
 *
 * Serial: 115200 baud 8N1, framed protocol in pan_tilt_protocol.h / PROTOCOL.md.
 */
#include <avr/interrupt.h>
#include <avr/io.h>
#include <avr/sleep.h>
#include <stdint.h>

#include "pan_tilt_protocol.h"
#include "pan_tilt_servo.h"

/* Build-time defaults (the host may change them with SET_CONFIG). Override with make CFLAGS_EXTRA=-D... */
#ifndef PT_DEFAULT_PAN_MIN
#define PT_DEFAULT_PAN_MIN 0u
#endif
#ifndef PT_DEFAULT_PAN_MAX
#define PT_DEFAULT_PAN_MAX 18000u
#endif
#ifndef PT_DEFAULT_TILT_MIN
#define PT_DEFAULT_TILT_MIN 0u
#endif
#ifndef PT_DEFAULT_TILT_MAX
#define PT_DEFAULT_TILT_MAX 18000u
#endif
#ifndef PT_DEFAULT_SLEW
#define PT_DEFAULT_SLEW 10000u /* cdeg/s: the original sketch moved 1° per 10 ms, about 100°/s */
#endif
#ifndef PT_DEFAULT_WATCHDOG_MS
#define PT_DEFAULT_WATCHDOG_MS 1000u /* the host sends at least one frame per 1 s when healthy */
#endif
#ifndef PT_DEFAULT_REPORT_MS
#define PT_DEFAULT_REPORT_MS 100u /* 10 Hz state, enough for joint_states of a 100°/s head */
#endif
#ifndef PT_HOME_CDEG
#define PT_HOME_CDEG 9000u /* servo centre: camera straight ahead */
#endif

#define BAUD 115200UL
#define PAN_PIN PB2
#define TILT_PIN PB3
#define PIN_MASK ((1u << PAN_PIN) | (1u << TILT_PIN))
/* Below this many ticks between the two pulse ends the second one is finished by waiting in the
 * ISR, because a new compare value that close could already have been passed. */
#define PULSE_GUARD_TICKS 64u

/* ---- shared between ISRs and the main loop ---- */
static volatile uint16_t g_goal[2] = {PT_HOME_CDEG, PT_HOME_CDEG};
static volatile uint16_t g_cur[2] = {PT_HOME_CDEG, PT_HOME_CDEG};
static volatile uint16_t g_step = 1;
static volatile uint16_t g_frames; /* 20 ms frames since reset, wraps */

/* Pulse end schedule for the running frame; only the Timer1 ISRs touch these. */
static uint16_t s_end_first, s_end_second;
static uint8_t s_mask_first, s_mask_second, s_phase;

#define RX_SIZE 64u /* power of two */
static volatile uint8_t g_rx[RX_SIZE];
static volatile uint8_t g_rx_head, g_rx_tail, g_rx_overflow;
#define TX_SIZE 64u
static volatile uint8_t g_tx[TX_SIZE];
static volatile uint8_t g_tx_head, g_tx_tail;

static pt_config g_cfg;
static uint8_t g_flags = PT_STATE_NO_GOAL;
static uint8_t g_rx_errors;

ISR(TIMER1_COMPA_vect) {
  PORTB |= PIN_MASK;
  uint16_t pan = g_cur[0], tilt = g_cur[1];
  uint16_t tp = pt_cdeg_to_ticks(pan), tt = pt_cdeg_to_ticks(tilt);
  if (tp == tt) {
    s_end_first = s_end_second = tp;
    s_mask_first = PIN_MASK;
    s_mask_second = 0;
  } else if (tp < tt) {
    s_end_first = tp;
    s_end_second = tt;
    s_mask_first = 1u << PAN_PIN;
    s_mask_second = 1u << TILT_PIN;
  } else {
    s_end_first = tt;
    s_end_second = tp;
    s_mask_first = 1u << TILT_PIN;
    s_mask_second = 1u << PAN_PIN;
  }
  s_phase = 0;
  OCR1B = s_end_first;
  /* The slew step for the next frame; the pulse of this frame is already fixed above. */
  uint16_t step = g_step;
  g_cur[0] = pt_slew(pan, g_goal[0], step);
  g_cur[1] = pt_slew(tilt, g_goal[1], step);
  ++g_frames;
}

ISR(TIMER1_COMPB_vect) {
  if (s_phase != 0) return;
  PORTB &= (uint8_t)~s_mask_first;
  if (!s_mask_second) {
    s_phase = 2;
    return;
  }
  if ((uint16_t)(s_end_second - s_end_first) < PULSE_GUARD_TICKS) {
    while (TCNT1 < s_end_second) {
    }
    PORTB &= (uint8_t)~s_mask_second;
    s_phase = 2;
    return;
  }
  /* The second edge comes through this vector again, with nothing after it. */
  OCR1B = s_end_second;
  s_mask_first = s_mask_second;
  s_mask_second = 0;
}

ISR(USART_RX_vect) {
  uint8_t b = UDR0;
  uint8_t next = (uint8_t)((g_rx_head + 1u) & (RX_SIZE - 1u));
  if (next == g_rx_tail) {
    g_rx_overflow = 1;
    return;
  }
  g_rx[g_rx_head] = b;
  g_rx_head = next;
}

ISR(USART_UDRE_vect) {
  if (g_tx_head == g_tx_tail) {
    UCSR0B &= (uint8_t)~(1u << UDRIE0);
    return;
  }
  UDR0 = g_tx[g_tx_tail];
  g_tx_tail = (uint8_t)((g_tx_tail + 1u) & (TX_SIZE - 1u));
}

/* Queues bytes for sending; waits for room, so a reply is never truncated. */
static void uart_write(const uint8_t* data, uint8_t n) {
  for (uint8_t i = 0; i < n; ++i) {
    uint8_t next = (uint8_t)((g_tx_head + 1u) & (TX_SIZE - 1u));
    while (next == g_tx_tail) {
    }
    g_tx[g_tx_head] = data[i];
    g_tx_head = next;
    UCSR0B |= (1u << UDRIE0);
  }
}

static void send_frame(uint8_t type, uint8_t seq, const uint8_t* payload, uint8_t len) {
  uint8_t out[PT_MAX_FRAME];
  uint8_t n = pt_encode(type, seq, payload, len, out);
  uart_write(out, n);
}

static void send_nak(uint8_t type, uint8_t seq, uint8_t error) {
  uint8_t p[2] = {type, error};
  ++g_rx_errors;
  send_frame(PT_NAK, seq, p, 2);
}

static void send_ack(uint8_t type, uint8_t seq, uint8_t flags) {
  uint8_t p[2] = {type, flags};
  send_frame(PT_ACK, seq, p, 2);
}

static void send_state(uint8_t seq) {
  pt_state s;
  cli();
  s.pan_cur = g_cur[0];
  s.tilt_cur = g_cur[1];
  s.pan_goal = g_goal[0];
  s.tilt_goal = g_goal[1];
  sei();
  s.flags = g_flags;
  if (s.pan_cur != s.pan_goal || s.tilt_cur != s.tilt_goal) s.flags |= PT_STATE_MOVING;
  s.rx_errors = g_rx_errors;
  uint8_t p[PT_STATE_SIZE];
  pt_state_pack(&s, p);
  send_frame(PT_STATE, seq, p, PT_STATE_SIZE);
}

static void send_config(uint8_t seq) {
  uint8_t p[PT_CONFIG_SIZE];
  pt_config_pack(&g_cfg, p);
  send_frame(PT_CONFIG, seq, p, PT_CONFIG_SIZE);
}

static void set_goal(uint16_t pan, uint16_t tilt) {
  cli();
  g_goal[0] = pan;
  g_goal[1] = tilt;
  sei();
}

static void apply_config(const pt_config* c) {
  g_cfg = *c;
  uint16_t step = pt_slew_step(c->slew_cdeg_per_s);
  uint16_t pan = pt_clamp_u16(g_goal[0], c->pan_min, c->pan_max);
  uint16_t tilt = pt_clamp_u16(g_goal[1], c->tilt_min, c->tilt_max);
  cli();
  g_step = step;
  g_goal[0] = pan;
  g_goal[1] = tilt;
  sei();
}

static void handle_frame(const pt_frame* f) {
  if (f->version != PT_VERSION) {
    send_nak(f->type, f->seq, PT_ERR_VERSION);
    return;
  }
  int expected = pt_request_length(f->type);
  if (expected < 0) {
    send_nak(f->type, f->seq, PT_ERR_TYPE);
    return;
  }
  if (expected != f->len) {
    send_nak(f->type, f->seq, PT_ERR_LENGTH);
    return;
  }
  switch (f->type) {
    case PT_SET_GOAL: {
      uint16_t pan_req = pt_get_u16(f->payload), tilt_req = pt_get_u16(f->payload + 2);
      uint16_t pan = pt_clamp_u16(pan_req, g_cfg.pan_min, g_cfg.pan_max);
      uint16_t tilt = pt_clamp_u16(tilt_req, g_cfg.tilt_min, g_cfg.tilt_max);
      uint8_t clamped = (pan != pan_req || tilt != tilt_req) ? PT_ACK_CLAMPED : 0u;
      set_goal(pan, tilt);
      g_flags = (uint8_t)((g_flags & ~(PT_STATE_CLAMPED | PT_STATE_NO_GOAL)) | (clamped ? PT_STATE_CLAMPED : 0u));
      send_ack(f->type, f->seq, clamped);
      break;
    }
    case PT_GET_STATE: send_state(f->seq); break;
    case PT_SET_CONFIG: {
      pt_config c;
      pt_config_unpack(f->payload, &c);
      if (!pt_config_valid(&c)) {
        send_nak(f->type, f->seq, PT_ERR_VALUE);
        return;
      }
      apply_config(&c);
      send_ack(f->type, f->seq, 0);
      break;
    }
    case PT_GET_CONFIG: send_config(f->seq); break;
  }
}

static void hardware_init(void) {
  DDRB |= PIN_MASK;
  PORTB &= (uint8_t)~PIN_MASK;
  /* Timer1 CTC (mode 4, TOP = OCR1A), clk/8: a 20 ms frame is 40000 ticks of 0.5 µs. */
  TCCR1A = 0;
  TCCR1B = (1u << WGM12) | (1u << CS11);
  OCR1A = PT_FRAME_TICKS - 1u;
  OCR1B = pt_cdeg_to_ticks(PT_HOME_CDEG);
  TIMSK1 = (1u << OCIE1A) | (1u << OCIE1B);
  /* 115200 baud needs double speed: UBRR 16 gives 117647 baud (+2.1 %), as the Arduino core does. */
  UCSR0A = (1u << U2X0);
  UBRR0 = (uint16_t)((F_CPU / (8UL * BAUD)) - 1UL);
  UCSR0C = (1u << UCSZ01) | (1u << UCSZ00);
  UCSR0B = (1u << RXEN0) | (1u << TXEN0) | (1u << RXCIE0);
}

int main(void) {
  pt_config c = {PT_DEFAULT_PAN_MIN,     PT_DEFAULT_PAN_MAX,     PT_DEFAULT_TILT_MIN, PT_DEFAULT_TILT_MAX,
                 PT_DEFAULT_SLEW,        PT_DEFAULT_WATCHDOG_MS, PT_DEFAULT_REPORT_MS};
  apply_config(&c);
  hardware_init();
  set_sleep_mode(SLEEP_MODE_IDLE);
  sei();

  pt_decoder dec;
  pt_decoder_init(&dec);
  pt_frame frame;
  uint16_t last_frames = 0, last_rx_frames = 0, last_report_frames = 0;

  for (;;) {
    while (g_rx_tail != g_rx_head) {
      uint8_t b = g_rx[g_rx_tail];
      g_rx_tail = (uint8_t)((g_rx_tail + 1u) & (RX_SIZE - 1u));
      pt_decoder_push(&dec, b);
      uint8_t err;
      int r;
      while ((r = pt_decoder_poll(&dec, &frame, &err)) != PT_POLL_NONE) {
        if (r == PT_POLL_ERROR) {
          send_nak(0, 0, err);
          continue;
        }
        cli();
        last_rx_frames = g_frames;
        sei();
        g_flags &= (uint8_t)~PT_STATE_WATCHDOG;
        handle_frame(&frame);
      }
    }
    if (g_rx_overflow) {
      g_rx_overflow = 0;
      send_nak(0, 0, PT_ERR_OVERFLOW);
    }

    cli();
    uint16_t now = g_frames;
    sei();
    if (now != last_frames) {
      last_frames = now;
      uint32_t silent_ms = (uint32_t)(uint16_t)(now - last_rx_frames) * (PT_FRAME_US / 1000u);
      if (g_cfg.watchdog_ms && !(g_flags & PT_STATE_WATCHDOG) && silent_ms >= g_cfg.watchdog_ms) {
        /* Host gone: stop where we are instead of finishing a move nobody supervises. */
        cli();
        g_goal[0] = g_cur[0];
        g_goal[1] = g_cur[1];
        sei();
        g_flags |= PT_STATE_WATCHDOG;
        send_state(0);
      }
      uint32_t since_report_ms = (uint32_t)(uint16_t)(now - last_report_frames) * (PT_FRAME_US / 1000u);
      if (g_cfg.report_ms && since_report_ms >= g_cfg.report_ms) {
        last_report_frames = now;
        send_state(0);
      }
    }

    /* Sleep until the next interrupt unless a byte arrived after the checks above. */
    cli();
    if (g_rx_tail == g_rx_head && !g_rx_overflow && g_frames == last_frames) {
      sleep_enable();
      sei();
      sleep_cpu();
      sleep_disable();
    } else {
      sei();
    }
  }
}
