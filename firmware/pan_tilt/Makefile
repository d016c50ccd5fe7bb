# Pan/tilt firmware (Arduino Uno, ATmega328P @ 16 MHz) with Debian's gcc-avr/avr-libc, and its
# host-side tools: the simavr harness and the protocol codec tool.
#   make            firmware ELF + HEX in $(BUILD)
#   make sim tool   host programs (need libsimavr-dev, libelf-dev)
#   make flash      upload with avrdude (PORT=/dev/arduino)
#   make size       flash/RAM use
BUILD ?= build
PORT ?= /dev/arduino
MCU = atmega328p
F_CPU = 16000000UL
CFLAGS_EXTRA ?=

AVR_CC = avr-gcc
AVR_OBJCOPY = avr-objcopy
AVR_CFLAGS = -mmcu=$(MCU) -DF_CPU=$(F_CPU) -Os -std=gnu99 -Wall -Wextra -Werror \
             -ffunction-sections -fdata-sections -Iinclude $(CFLAGS_EXTRA)
AVR_LDFLAGS = -mmcu=$(MCU) -Wl,--gc-sections

HOST_CC ?= cc
HOST_CFLAGS = -O2 -std=gnu99 -Wall -Wextra -Iinclude -I/usr/include/simavr

FW_SRC = src/main.c
FW_DEPS = $(FW_SRC) include/pan_tilt_protocol.h include/pan_tilt_servo.h

.PHONY: all sim tool size flash clean
all: $(BUILD)/pan_tilt.elf $(BUILD)/pan_tilt.hex

$(BUILD):
	mkdir -p $(BUILD)

$(BUILD)/pan_tilt.elf: $(FW_DEPS) | $(BUILD)
	$(AVR_CC) $(AVR_CFLAGS) $(AVR_LDFLAGS) -o $@ $(FW_SRC)

$(BUILD)/pan_tilt.hex: $(BUILD)/pan_tilt.elf
	$(AVR_OBJCOPY) -O ihex -R .eeprom $< $@

sim: $(BUILD)/pan_tilt_sim
$(BUILD)/pan_tilt_sim: sim/pan_tilt_sim.c | $(BUILD)
	$(HOST_CC) $(HOST_CFLAGS) -o $@ $< -lsimavrparts -lsimavr -lelf -lpthread -lutil

tool: $(BUILD)/pan_tilt_codec
$(BUILD)/pan_tilt_codec: tools/pan_tilt_codec.c include/pan_tilt_protocol.h include/pan_tilt_servo.h | $(BUILD)
	$(HOST_CC) $(HOST_CFLAGS) -Werror -o $@ $<

size: $(BUILD)/pan_tilt.elf
	avr-size -C --mcu=$(MCU) $<

flash: $(BUILD)/pan_tilt.hex
	avrdude -p $(MCU) -c arduino -P $(PORT) -b 115200 -U flash:w:$<:i

clean:
	rm -rf $(BUILD)
