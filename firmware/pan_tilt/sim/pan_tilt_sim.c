/* simavr harness for the pan/tilt firmware: runs the real ELF on a simulated ATmega328P,
 * connects its UART and records the servo pulse widths on PB2 (pan, Uno pin 10) and PB3
 * (tilt, Uno pin 11) from the simulated pin changes.
 *
 * Two modes:
 *   script:   pan_tilt_sim --script in.txt --duration S [--uart-log out.txt] [--pulse-log p.txt] [fw.elf]
 *             in.txt lines "<t_ms> <hex bytes>" are fed to the UART at AVR time t_ms, paced at
 *             the line's byte rate; runs S seconds of AVR time as fast as it can (deterministic).
 *   realtime: pan_tilt_sim --pty LINK [--duration S] [--pulse-log p.txt] [fw.elf]
 *             the UART becomes a pseudo-terminal (simavr's uart_pty) symlinked at LINK, and the
 *             AVR clock is held to the wall clock so host timeouts mean what they say.
 *
 * --remove-logs deletes the log files at exit (temporary files of a launch).
 * Logs: uart-log lines "<t_us> <byte hex>"; pulse-log lines "<pin> <rise_us> <width_us>" with
 * pin "pan" or "tilt". At the end a line "stats cycles=<n> sleep_cycles=<n> pulses=<n>" goes to
 * stdout. Exit code 0 on a clean run, 2 on bad arguments, 3 if the firmware crashed or stopped.
 * Without an ELF argument, pan_tilt.elf next to this executable is used.
 */
#define _GNU_SOURCE
#include <errno.h>
#include <libgen.h>
#include <limits.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include <simavr/avr_ioport.h>
#include <simavr/avr_uart.h>
#include <simavr/parts/uart_pty.h>
#include <simavr/sim_avr.h>
#include <simavr/sim_cycle_timers.h>
#include <simavr/sim_time.h>
#include <simavr/sim_elf.h>

#define F_CPU_HZ 16000000.0
/* One 8N1 byte at the firmware's 117647 baud (UBRR 16, U2X) lasts 85 µs = 1360 cycles. */
#define BYTE_CYCLES 1360u

typedef struct {
  uint64_t t_cycles;
  uint8_t byte;
} pending_byte;

static volatile sig_atomic_t g_stop;
static avr_t* g_avr;
static FILE* g_pulse_log;
static FILE* g_uart_log;
static uint64_t g_rise[2];
static int g_high[2];
static unsigned long g_pulses;
static int g_xoff;

static void on_signal(int sig) {
  (void)sig;
  g_stop = 1;
}

static uint64_t g_sleep_cycles;

/* simavr calls this for every idle stretch; it replaces the default usleep so script mode runs
 * as fast as possible (realtime mode paces itself in the main loop) and counts idle cycles. */
static void on_sleep(avr_t* avr, avr_cycle_count_t how_long) {
  (void)avr;
  g_sleep_cycles += how_long + 1u;
}

static double cycles_to_us(uint64_t c) { return (double)c * 1e6 / F_CPU_HZ; }

static void on_pin(struct avr_irq_t* irq, uint32_t value, void* param) {
  (void)irq;
  int axis = (int)(intptr_t)param;
  uint64_t now = g_avr->cycle;
  if (value && !g_high[axis]) {
    g_high[axis] = 1;
    g_rise[axis] = now;
  } else if (!value && g_high[axis]) {
    g_high[axis] = 0;
    ++g_pulses;
    if (g_pulse_log)
      fprintf(g_pulse_log, "%s %.3f %.3f\n", axis ? "tilt" : "pan", cycles_to_us(g_rise[axis]),
              cycles_to_us(now - g_rise[axis]));
  }
}

static void on_uart_out(struct avr_irq_t* irq, uint32_t value, void* param) {
  (void)irq;
  (void)param;
  if (g_uart_log) fprintf(g_uart_log, "%.1f %02x\n", cycles_to_us(g_avr->cycle), value & 0xFFu);
}

static void on_xon(struct avr_irq_t* irq, uint32_t value, void* param) {
  (void)irq;
  (void)value;
  (void)param;
  g_xoff = 0;
}

static void on_xoff(struct avr_irq_t* irq, uint32_t value, void* param) {
  (void)irq;
  (void)value;
  (void)param;
  g_xoff = 1;
}

/* Reads "<t_ms> <hex>..." lines; returns the number of bytes or -1. */
static long load_script(const char* path, pending_byte** out) {
  FILE* f = fopen(path, "r");
  if (!f) {
    fprintf(stderr, "pan_tilt_sim: cannot open script %s: %s\n", path, strerror(errno));
    return -1;
  }
  size_t cap = 1024, n = 0;
  pending_byte* v = malloc(cap * sizeof *v);
  char* line = NULL;
  size_t line_cap = 0;
  long lineno = 0;
  while (getline(&line, &line_cap, f) > 0) {
    ++lineno;
    char* p = line;
    char* end;
    double t_ms = strtod(p, &end);
    if (end == p) continue; /* blank or comment line */
    uint64_t t = (uint64_t)(t_ms * F_CPU_HZ / 1000.0);
    p = end;
    for (;;) {
      while (*p == ' ' || *p == '\t') ++p;
      if (*p == '\n' || *p == '\0' || *p == '#') break;
      unsigned long b = strtoul(p, &end, 16);
      if (end == p || b > 0xFF) {
        fprintf(stderr, "pan_tilt_sim: %s:%ld: bad byte\n", path, lineno);
        free(v);
        free(line);
        fclose(f);
        return -1;
      }
      p = end;
      if (n == cap) v = realloc(v, (cap *= 2) * sizeof *v);
      v[n].t_cycles = t;
      v[n].byte = (uint8_t)b;
      ++n;
    }
  }
  free(line);
  fclose(f);
  *out = v;
  return (long)n;
}

static void default_elf(char* buf, size_t n) {
  char exe[PATH_MAX];
  ssize_t k = readlink("/proc/self/exe", exe, sizeof exe - 1);
  if (k <= 0) {
    snprintf(buf, n, "pan_tilt.elf");
    return;
  }
  exe[k] = '\0';
  snprintf(buf, n, "%s/pan_tilt.elf", dirname(exe));
}

static double wall_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + ts.tv_nsec * 1e-9;
}

/* Realtime mode: every PACE_US of AVR time, wait until the wall clock has caught up. Without
 * this tick a sleeping AVR would jump to its next timer interrupt (up to 20 ms ahead), and a
 * byte from the pty would be answered only after the host had waited out that jump. */
#define PACE_US 250u
static double g_wall0;

static avr_cycle_count_t on_pace(avr_t* avr, avr_cycle_count_t when, void* param) {
  (void)param;
  double ahead = (double)avr->cycle / F_CPU_HZ - (wall_s() - g_wall0);
  if (ahead > 0.0) {
    struct timespec ts = {0, (long)(ahead * 1e9)};
    nanosleep(&ts, NULL);
  }
  return when + avr_usec_to_cycles(avr, PACE_US);
}

int main(int argc, char** argv) {
  const char *script = NULL, *pty_link = NULL, *uart_log = NULL, *pulse_log = NULL, *elf = NULL;
  double duration = -1.0;
  int remove_logs = 0;
  for (int i = 1; i < argc; ++i) {
    if (!strcmp(argv[i], "--script") && i + 1 < argc) script = argv[++i];
    else if (!strcmp(argv[i], "--pty") && i + 1 < argc) pty_link = argv[++i];
    else if (!strcmp(argv[i], "--uart-log") && i + 1 < argc) uart_log = argv[++i];
    else if (!strcmp(argv[i], "--pulse-log") && i + 1 < argc) pulse_log = argv[++i];
    else if (!strcmp(argv[i], "--duration") && i + 1 < argc) duration = atof(argv[++i]);
    else if (!strcmp(argv[i], "--remove-logs")) remove_logs = 1;
    else if (!strncmp(argv[i], "__", 2)) continue; /* roslaunch appends __name:= and __log:= */
    else if (argv[i][0] != '-' && !elf) elf = argv[i];
    else {
      fprintf(stderr, "usage: %s (--script FILE --duration S | --pty LINK [--duration S]) "
                      "[--uart-log FILE] [--pulse-log FILE] [--remove-logs] [fw.elf]\n", argv[0]);
      return 2;
    }
  }
  if ((!script) == (!pty_link) || (script && duration <= 0)) {
    fprintf(stderr, "pan_tilt_sim: need exactly one of --script (with --duration) or --pty\n");
    return 2;
  }
  char elf_buf[PATH_MAX];
  if (!elf) {
    default_elf(elf_buf, sizeof elf_buf);
    elf = elf_buf;
  }

  elf_firmware_t fw;
  memset(&fw, 0, sizeof fw);
  if (elf_read_firmware(elf, &fw) != 0) {
    fprintf(stderr, "pan_tilt_sim: cannot read firmware %s\n", elf);
    return 2;
  }
  g_avr = avr_make_mcu_by_name("atmega328p");
  if (!g_avr) return 2;
  avr_init(g_avr);
  avr_load_firmware(g_avr, &fw);
  g_avr->frequency = (uint32_t)F_CPU_HZ;
  g_avr->log = LOG_ERROR;
  g_avr->sleep = on_sleep;

  if (uart_log && *uart_log && !(g_uart_log = fopen(uart_log, "w"))) return 2;
  if (pulse_log && *pulse_log && !(g_pulse_log = fopen(pulse_log, "w"))) return 2; /* "" = no log */
  if (pty_link && g_pulse_log) setvbuf(g_pulse_log, NULL, _IOLBF, 0);

  avr_irq_register_notify(avr_io_getirq(g_avr, AVR_IOCTL_IOPORT_GETIRQ('B'), 2), on_pin, (void*)0);
  avr_irq_register_notify(avr_io_getirq(g_avr, AVR_IOCTL_IOPORT_GETIRQ('B'), 3), on_pin, (void*)1);
  uint32_t flags = 0;
  avr_ioctl(g_avr, AVR_IOCTL_UART_GET_FLAGS('0'), &flags);
  flags &= ~(uint32_t)(AVR_UART_FLAG_STDIO | AVR_UART_FLAG_POLL_SLEEP);
  avr_ioctl(g_avr, AVR_IOCTL_UART_SET_FLAGS('0'), &flags);
  avr_irq_register_notify(avr_io_getirq(g_avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUTPUT), on_uart_out, NULL);

  signal(SIGINT, on_signal);
  signal(SIGTERM, on_signal);

  pending_byte* input = NULL;
  long n_input = 0, next_input = 0;
  uint64_t next_feed_cycle = 0;
  avr_irq_t* uart_in = avr_io_getirq(g_avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_INPUT);
  uart_pty_t pty;
  if (script) {
    n_input = load_script(script, &input);
    if (n_input < 0) return 2;
    avr_irq_register_notify(avr_io_getirq(g_avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUT_XON), on_xon, NULL);
    avr_irq_register_notify(avr_io_getirq(g_avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUT_XOFF), on_xoff, NULL);
  } else {
    memset(&pty, 0, sizeof pty);
    uart_pty_init(g_avr, &pty);
    uart_pty_connect(&pty, '0');
    unlink(pty_link);
    if (symlink(pty.pty.slavename, pty_link) != 0) {
      fprintf(stderr, "pan_tilt_sim: cannot link %s -> %s: %s\n", pty_link, pty.pty.slavename, strerror(errno));
      return 2;
    }
    fprintf(stderr, "pan_tilt_sim: firmware %s on %s (%s)\n", elf, pty_link, pty.pty.slavename);
  }

  uint64_t end_cycle = duration > 0 ? (uint64_t)(duration * F_CPU_HZ) : UINT64_MAX;
  g_wall0 = wall_s();
  if (pty_link) avr_cycle_timer_register_usec(g_avr, PACE_US, on_pace, NULL);
  int state = cpu_Running, rc = 0;
  while (!g_stop && g_avr->cycle < end_cycle) {
    if (script) {
      /* Feed the next byte once its time has come, one byte time after the previous one. */
      while (next_input < n_input && !g_xoff && g_avr->cycle >= input[next_input].t_cycles &&
             g_avr->cycle >= next_feed_cycle) {
        avr_raise_irq(uart_in, input[next_input].byte);
        ++next_input;
        next_feed_cycle = g_avr->cycle + BYTE_CYCLES;
      }
    }
    state = avr_run(g_avr);
    if (state == cpu_Done || state == cpu_Crashed) {
      fprintf(stderr, "pan_tilt_sim: firmware %s at cycle %llu\n", state == cpu_Done ? "stopped" : "crashed",
              (unsigned long long)g_avr->cycle);
      rc = 3;
      break;
    }
  }
  if (pty_link) {
    /* No uart_pty_stop(): in simavr 1.6 it joins a pty thread that ignores the stop request and
     * hangs; exiting the process ends that thread. */
    unlink(pty_link);
  }
  printf("stats cycles=%llu sleep_cycles=%llu pulses=%lu fed=%ld/%ld\n", (unsigned long long)g_avr->cycle,
         (unsigned long long)g_sleep_cycles, g_pulses, next_input, n_input);
  if (g_uart_log) fclose(g_uart_log);
  if (g_pulse_log) fclose(g_pulse_log);
  if (remove_logs) {
    if (uart_log && *uart_log) unlink(uart_log);
    if (pulse_log && *pulse_log) unlink(pulse_log);
  }
  free(input);
  return rc;
}
