/* Serial protocol between the IANA host and the pan/tilt firmware (see PROTOCOL.md).
 *
 * Plain C99, no AVR headers: the same codec compiles into the firmware, the host codec tool
 * and the tests, so both ends cannot drift apart. All multi-byte fields are little-endian.
 *
 * Frame: START LEN VER TYPE SEQ PAYLOAD[LEN] CRC_LO CRC_HI
 *   CRC = CRC-16/CCITT-FALSE (polynomial 0x1021, init 0xFFFF, no reflection, no final xor) over
 *   LEN..PAYLOAD. A CRC-8 was tried first: in the simulator fuzz test it let 1 of 4000 damaged
 *   frames through (an inserted byte), as its 1/256 miss rate for non-bit-flip damage predicts.
 */
#ifndef PAN_TILT_PROTOCOL_H
#define PAN_TILT_PROTOCOL_H

#include <stdint.h>
#include <string.h>

#ifdef __cplusplus
extern "C" {
#endif

#define PT_START 0xA5u
#define PT_VERSION 1u
#define PT_HEADER_SIZE 5u  /* START LEN VER TYPE SEQ */
#define PT_MAX_PAYLOAD 16u /* longest payload (CONFIG, 14 bytes) plus room for growth */
#define PT_CRC_SIZE 2u
#define PT_MAX_FRAME (PT_HEADER_SIZE + PT_MAX_PAYLOAD + PT_CRC_SIZE)

/* Host -> firmware. */
#define PT_SET_GOAL 0x01u   /* u16 pan, u16 tilt [servo centidegrees]; reply ACK or NAK */
#define PT_GET_STATE 0x02u  /* empty; reply STATE */
#define PT_SET_CONFIG 0x03u /* pt_config; reply ACK or NAK */
#define PT_GET_CONFIG 0x04u /* empty; reply CONFIG */
/* Firmware -> host. */
#define PT_ACK 0x81u    /* u8 acked type, u8 ack flags */
#define PT_NAK 0x82u    /* u8 rejected type (0 if unknown), u8 error code */
#define PT_STATE 0x83u  /* pt_state; seq 0 when sent unsolicited (periodic or watchdog) */
#define PT_CONFIG 0x84u /* pt_config */

/* NAK error codes. */
#define PT_ERR_NONE 0u
#define PT_ERR_CRC 1u      /* checksum mismatch (frame dropped, decoder resynchronised) */
#define PT_ERR_VERSION 2u  /* frame is intact but VER != PT_VERSION */
#define PT_ERR_LENGTH 3u   /* LEN > PT_MAX_PAYLOAD or wrong for the type */
#define PT_ERR_TYPE 4u     /* unknown TYPE */
#define PT_ERR_VALUE 5u    /* payload values are inconsistent (e.g. min > max) */
#define PT_ERR_OVERFLOW 6u /* receive buffer overrun: bytes were lost */

/* ACK flags. */
#define PT_ACK_CLAMPED 0x01u /* the goal was outside the limits and was clamped */

/* STATE flags. */
#define PT_STATE_MOVING 0x01u   /* current != goal on some axis */
#define PT_STATE_WATCHDOG 0x02u /* host silent for watchdog_ms: goal frozen at current */
#define PT_STATE_CLAMPED 0x04u  /* the last goal was clamped to the limits */
#define PT_STATE_NO_GOAL 0x08u  /* no goal received since reset: holding the home pose */

#define PT_SERVO_MAX_CDEG 18000u /* 180.00 degrees of servo travel */

typedef struct {
  uint8_t type;
  uint8_t seq;
  uint8_t version;
  uint8_t len;
  uint8_t payload[PT_MAX_PAYLOAD];
} pt_frame;

typedef struct {
  uint16_t pan_cur, tilt_cur;   /* centidegrees the servos are driven to now */
  uint16_t pan_goal, tilt_goal; /* centidegrees they slew towards */
  uint8_t flags;                /* PT_STATE_* */
  uint8_t rx_errors;            /* rejected frames since reset, wraps at 256 */
} pt_state;
#define PT_STATE_SIZE 10u

typedef struct {
  uint16_t pan_min, pan_max;   /* centidegrees, mechanical limits */
  uint16_t tilt_min, tilt_max; /* centidegrees */
  uint16_t slew_cdeg_per_s;    /* speed limit of both axes, > 0 */
  uint16_t watchdog_ms;        /* hold position after this much host silence; 0 = off */
  uint16_t report_ms;          /* period of unsolicited STATE frames; 0 = off */
} pt_config;
#define PT_CONFIG_SIZE 14u

static inline uint16_t pt_crc16_update(uint16_t crc, uint8_t byte) {
  crc ^= (uint16_t)((uint16_t)byte << 8);
  for (uint8_t i = 0; i < 8; ++i) crc = (uint16_t)((crc & 0x8000u) ? ((unsigned)crc << 1) ^ 0x1021u : ((unsigned)crc << 1));
  return crc;
}

static inline uint16_t pt_crc16(const uint8_t* data, uint8_t n) {
  uint16_t crc = 0xFFFFu;
  for (uint8_t i = 0; i < n; ++i) crc = pt_crc16_update(crc, data[i]);
  return crc;
}

static inline void pt_put_u16(uint8_t* p, uint16_t v) {
  p[0] = (uint8_t)(v & 0xFFu);
  p[1] = (uint8_t)(v >> 8);
}

static inline uint16_t pt_get_u16(const uint8_t* p) { return (uint16_t)(p[0] | ((uint16_t)p[1] << 8)); }

/* Writes a complete frame into out (at least PT_MAX_FRAME bytes); returns its size, 0 if len is too big. */
static inline uint8_t pt_encode(uint8_t type, uint8_t seq, const uint8_t* payload, uint8_t len, uint8_t* out) {
  if (len > PT_MAX_PAYLOAD) return 0;
  out[0] = PT_START;
  out[1] = len;
  out[2] = PT_VERSION;
  out[3] = type;
  out[4] = seq;
  if (len) memcpy(out + PT_HEADER_SIZE, payload, len);
  pt_put_u16(out + PT_HEADER_SIZE + len, pt_crc16(out + 1, (uint8_t)(PT_HEADER_SIZE - 1u + len)));
  return (uint8_t)(PT_HEADER_SIZE + len + PT_CRC_SIZE);
}

static inline void pt_state_pack(const pt_state* s, uint8_t* p) {
  pt_put_u16(p + 0, s->pan_cur);
  pt_put_u16(p + 2, s->tilt_cur);
  pt_put_u16(p + 4, s->pan_goal);
  pt_put_u16(p + 6, s->tilt_goal);
  p[8] = s->flags;
  p[9] = s->rx_errors;
}

static inline void pt_state_unpack(const uint8_t* p, pt_state* s) {
  s->pan_cur = pt_get_u16(p + 0);
  s->tilt_cur = pt_get_u16(p + 2);
  s->pan_goal = pt_get_u16(p + 4);
  s->tilt_goal = pt_get_u16(p + 6);
  s->flags = p[8];
  s->rx_errors = p[9];
}

static inline void pt_config_pack(const pt_config* c, uint8_t* p) {
  pt_put_u16(p + 0, c->pan_min);
  pt_put_u16(p + 2, c->pan_max);
  pt_put_u16(p + 4, c->tilt_min);
  pt_put_u16(p + 6, c->tilt_max);
  pt_put_u16(p + 8, c->slew_cdeg_per_s);
  pt_put_u16(p + 10, c->watchdog_ms);
  pt_put_u16(p + 12, c->report_ms);
}

static inline void pt_config_unpack(const uint8_t* p, pt_config* c) {
  c->pan_min = pt_get_u16(p + 0);
  c->pan_max = pt_get_u16(p + 2);
  c->tilt_min = pt_get_u16(p + 4);
  c->tilt_max = pt_get_u16(p + 6);
  c->slew_cdeg_per_s = pt_get_u16(p + 8);
  c->watchdog_ms = pt_get_u16(p + 10);
  c->report_ms = pt_get_u16(p + 12);
}

/* A config is usable when each axis range lies in 0..180 degrees and the slew rate is positive. */
static inline int pt_config_valid(const pt_config* c) {
  return c->pan_min <= c->pan_max && c->pan_max <= PT_SERVO_MAX_CDEG && c->tilt_min <= c->tilt_max &&
         c->tilt_max <= PT_SERVO_MAX_CDEG && c->slew_cdeg_per_s > 0;
}

/* Expected payload length of a host->firmware type, or -1 for an unknown type. */
static inline int pt_request_length(uint8_t type) {
  switch (type) {
    case PT_SET_GOAL: return 4;
    case PT_GET_STATE: return 0;
    case PT_SET_CONFIG: return (int)PT_CONFIG_SIZE;
    case PT_GET_CONFIG: return 0;
    default: return -1;
  }
}

/* Streaming decoder. Bytes go in with pt_decoder_push; pt_decoder_poll is then called until it
 * returns PT_POLL_NONE, because one byte can complete a frame that was hidden behind a bogus
 * start byte. A rejected candidate frame drops only its start byte, so a real frame that began
 * inside the rejected bytes is still found (resynchronisation). */
#define PT_POLL_NONE 0  /* need more bytes */
#define PT_POLL_FRAME 1 /* *out holds a frame with a valid CRC (its version may still differ) */
#define PT_POLL_ERROR 2 /* a candidate frame was rejected; *error holds PT_ERR_CRC or PT_ERR_LENGTH */

typedef struct {
  uint8_t buf[PT_MAX_FRAME];
  uint8_t n;
  uint16_t garbage; /* bytes skipped while looking for a start byte, saturating */
} pt_decoder;

static inline void pt_decoder_init(pt_decoder* d) {
  d->n = 0;
  d->garbage = 0;
}

static inline void pt_decoder_drop(pt_decoder* d, uint8_t k) {
  if (k >= d->n) {
    d->n = 0;
    return;
  }
  memmove(d->buf, d->buf + k, (size_t)(d->n - k));
  d->n = (uint8_t)(d->n - k);
}

/* Returns 0 when the byte was stored, 1 when the buffer was full (call poll first). */
static inline int pt_decoder_push(pt_decoder* d, uint8_t byte) {
  if (d->n >= PT_MAX_FRAME) return 1;
  d->buf[d->n++] = byte;
  return 0;
}

static inline int pt_decoder_poll(pt_decoder* d, pt_frame* out, uint8_t* error) {
  for (;;) {
    uint8_t skip = 0;
    while (skip < d->n && d->buf[skip] != PT_START) ++skip;
    if (skip) {
      if (d->garbage < 0xFFFFu - skip) d->garbage = (uint16_t)(d->garbage + skip);
      pt_decoder_drop(d, skip);
    }
    if (d->n < 2) return PT_POLL_NONE;
    uint8_t len = d->buf[1];
    if (len > PT_MAX_PAYLOAD) {
      pt_decoder_drop(d, 1);
      *error = PT_ERR_LENGTH;
      return PT_POLL_ERROR;
    }
    uint8_t total = (uint8_t)(PT_HEADER_SIZE + len + PT_CRC_SIZE);
    if (d->n < total) return PT_POLL_NONE;
    if (pt_crc16(d->buf + 1, (uint8_t)(total - 1u - PT_CRC_SIZE)) != pt_get_u16(d->buf + total - PT_CRC_SIZE)) {
      pt_decoder_drop(d, 1);
      *error = PT_ERR_CRC;
      return PT_POLL_ERROR;
    }
    out->len = len;
    out->version = d->buf[2];
    out->type = d->buf[3];
    out->seq = d->buf[4];
    if (len) memcpy(out->payload, d->buf + PT_HEADER_SIZE, len);
    pt_decoder_drop(d, total);
    return PT_POLL_FRAME;
  }
}

#ifdef __cplusplus
}
#endif

#endif /* PAN_TILT_PROTOCOL_H */
