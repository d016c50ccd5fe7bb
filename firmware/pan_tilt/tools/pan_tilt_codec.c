/* Host command-line front end of the firmware's own codec (pan_tilt_protocol.h), so the tests can
 * check the C codec against the PROTOCOL.md vectors and the Python codec.
 *   pan_tilt_codec crc HEX...                  -> CRC-16 of the bytes, four hex digits
 *   pan_tilt_codec encode TYPE SEQ [HEX...]    -> the frame, hex bytes separated by spaces
 *   pan_tilt_codec decode HEX...               -> one line per event: "frame TYPE SEQ VER PAYLOAD" or "error CODE"
 *   pan_tilt_codec ticks CDEG                  -> servo pulse length in timer ticks (0.5 µs)
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "pan_tilt_protocol.h"
#include "pan_tilt_servo.h"

static int parse_bytes(int argc, char** argv, uint8_t* out, int max) {
  int n = 0;
  for (int i = 0; i < argc; ++i) {
    char* end;
    unsigned long v = strtoul(argv[i], &end, 16);
    if (*end || end == argv[i] || v > 0xFF || n >= max) return -1;
    out[n++] = (uint8_t)v;
  }
  return n;
}

int main(int argc, char** argv) {
  static uint8_t bytes[4096];
  if (argc < 2) {
    fprintf(stderr, "usage: pan_tilt_codec crc|encode|decode|ticks ...\n");
    return 2;
  }
  if (!strcmp(argv[1], "crc")) {
    int n = parse_bytes(argc - 2, argv + 2, bytes, 255);
    if (n < 0) return 2;
    printf("%04x\n", pt_crc16(bytes, (uint8_t)n));
    return 0;
  }
  if (!strcmp(argv[1], "encode") && argc >= 4) {
    uint8_t head[2];
    if (parse_bytes(2, argv + 2, head, 2) != 2) return 2;
    int n = parse_bytes(argc - 4, argv + 4, bytes, PT_MAX_PAYLOAD + 1);
    if (n < 0) return 2;
    uint8_t out[PT_MAX_FRAME];
    uint8_t k = pt_encode(head[0], head[1], bytes, (uint8_t)n, out);
    if (!k) return 1;
    for (uint8_t i = 0; i < k; ++i) printf(i ? " %02x" : "%02x", out[i]);
    printf("\n");
    return 0;
  }
  if (!strcmp(argv[1], "decode")) {
    int n = parse_bytes(argc - 2, argv + 2, bytes, (int)sizeof bytes);
    if (n < 0) return 2;
    pt_decoder d;
    pt_decoder_init(&d);
    pt_frame f;
    uint8_t err;
    for (int i = 0; i < n; ++i) {
      pt_decoder_push(&d, bytes[i]);
      int r;
      while ((r = pt_decoder_poll(&d, &f, &err)) != PT_POLL_NONE) {
        if (r == PT_POLL_ERROR) {
          printf("error %u\n", err);
          continue;
        }
        printf("frame %02x %02x %02x", f.type, f.seq, f.version);
        for (uint8_t j = 0; j < f.len; ++j) printf(" %02x", f.payload[j]);
        printf("\n");
      }
    }
    return 0;
  }
  if (!strcmp(argv[1], "ticks") && argc == 3) {
    printf("%u\n", pt_cdeg_to_ticks((uint16_t)atoi(argv[2])));
    return 0;
  }
  fprintf(stderr, "pan_tilt_codec: bad arguments\n");
  return 2;
}
