# port/bare/bare.mk: the bare-metal port's targets (the top Makefile includes it).
#
#   make cross [TARGET=cortex-m] [FLOAT=0]
#       the image build/cortex-m/isph.elf: the core (src/*.c, unchanged), the
#       board's command line (src/cli/board/), the bare port, the Cortex-M
#       start-up and the built-in case CROSS_CASE compiled in as a C table. Single precision unless FLOAT=0
#       is given (then build/cortex-m-double/, doubles in software on the M4).
#   make cross-run
#       runs the image under qemu-system-arm (QEMU_MACHINE, semihosting) for
#       CROSS_STEPS steps, runs the host build of the same precision on the
#       same case and steps, prints both fingerprints and MATCH, or MISMATCH
#       with the first step and array where the bits part (a per-step trace of
#       both, diffed); exit status 1 on a mismatch.
#   make cross-trace
#       both traces and their comparison, match or not.
#   make cross-run-256k, make cross-run-1m
#       cross-run on a board with 256 KiB or 1 MiB of RAM (see below).
#   make size
#       text/data/bss of the float and double images, the arena bytes per
#       particle on the target (asked of the images under qemu), and the
#       largest scene of the built-in case's mix in 256 KiB and in 1 MiB.
#
# Variables: CROSS_CASE (compiled in), CROSS_STEPS, CROSS_DIR (build folder;
# the double image goes to CROSS_DIR-double), CROSS_RAM, CROSS_ARENA,
# CROSS_HEAP, CROSS_STACK, CROSS_RAM_FILE (bytes), CROSS_LIBC, CROSS_EXTRA_CFLAGS
# (e.g. -DISPH_BARE_RAM_FILES=0: no RAM files),
# QEMU_MACHINE, QEMU_FLAGS (e.g. '-icount shift=0': the board's clock then
# counts one nanosecond per instruction executed).
#
# Needs arm-none-eabi-gcc with newlib (Debian gcc-arm-none-eabi,
# libnewlib-arm-none-eabi) and qemu-system-arm (Debian qemu-system-arm).

TARGET ?= cortex-m
CROSS_CASE ?= cases/dam_break_small.case
CROSS_STEPS ?= 250
# the target is single precision unless FLOAT is given on the command line
CROSS_FLOAT := $(if $(filter command line,$(origin FLOAT)),$(FLOAT),1)
# build folders: CROSS_DIR (float) and CROSS_DIR-double
CROSS_DIR ?= build/$(TARGET)
CROSS_BUILD ?= $(CROSS_DIR)$(if $(filter 0,$(CROSS_FLOAT)),-double)
CROSS_PREFIX ?= arm-none-eabi-
CROSS_CC ?= $(CROSS_PREFIX)gcc
CROSS_SIZE ?= $(CROSS_PREFIX)size
CROSS_NM ?= $(CROSS_PREFIX)nm
# Cortex-M4 with its single-precision FPU, hard-float calling convention
CROSS_ARCH ?= -mcpu=cortex-m4 -mfpu=fpv4-sp-d16 -mfloat-abi=hard -mthumb
CROSS_LDSCRIPT ?= port/bare/cortex-m/cortex-m.ld
# bytes: the RAM the link may fill (mps2-an386: 4 MiB), the solver's arena
# (static), the C library's heap, the stack
CROSS_RAM ?= 4194304
CROSS_ARENA ?= 3145728
CROSS_HEAP ?= 16384
CROSS_STACK ?= 16384
# bytes of each of the two RAM files (port/bare/bare.h): the binary state of
# the built-in case takes 53 KiB in float, 104 KiB in double
CROSS_RAM_FILE ?= 131072
CROSS_EXTRA_CFLAGS ?=
QEMU_SYSTEM_ARM ?= qemu-system-arm
QEMU_MACHINE ?= mps2-an386
QEMU_FLAGS ?=
CROSS_TIMEOUT ?= 600
# case keys changed for both runs of cross-run: KEY=VALUE words, ',' between
# the components of a vector (domain=0,0,1,1)
CROSS_SETS ?=

CROSS_CPPFLAGS = -Iinclude -Isrc -Iport -Iport/bare -DISPH_REAL_FLOAT=$(CROSS_FLOAT) \
  -DISPH_BARE_ARENA_BYTES=$(CROSS_ARENA) -DISPH_BARE_RAM_FILE_BYTES=$(CROSS_RAM_FILE)
CROSS_CFLAGS = $(WARN) $(FPFLAGS) $(OPT) $(CROSS_ARCH) -ffunction-sections -fdata-sections $(CROSS_EXTRA_CFLAGS)
# The C library: newlib (full: its printf has %llu, which the core's messages
# use; CROSS_LIBC='--specs=nano.specs -u _printf_float' links newlib-nano,
# smaller, whose printf prints %llu as "lu")
CROSS_LIBC ?=
CROSS_LDFLAGS = $(CROSS_ARCH) -nostartfiles $(CROSS_LIBC) -T $(CROSS_LDSCRIPT) \
  -Wl,--gc-sections -Wl,--defsym=__ram_size=$(CROSS_RAM) -Wl,--defsym=__heap_size=$(CROSS_HEAP) \
  -Wl,--defsym=__stack_size=$(CROSS_STACK) \
  -Wl,-Map=$(CROSS_BUILD)/isph.map
CROSS_LDLIBS = -lm

CROSS_CORE_OBJ = $(patsubst src/%.c,$(CROSS_BUILD)/src/%.o,$(CORE_SRC))
CROSS_PORT_SRC = port/bare/port_bare.c src/cli/board/main.c \
  port/bare/cortex-m/startup.c port/bare/cortex-m/semihost.c port/bare/cortex-m/syscalls.c
CROSS_PORT_OBJ = $(patsubst %.c,$(CROSS_BUILD)/%.o,$(CROSS_PORT_SRC))
CROSS_CASE_C = $(CROSS_BUILD)/case_text.c
CROSS_ELF = $(CROSS_BUILD)/isph.elf
# the host build of the same precision, for the comparison
CROSS_HOST = $(CROSS_BUILD)/host
CROSS_HOST_TRACE = $(CROSS_HOST)/tests/trace

# the flags of every build that changes the objects: a change rebuilds
CROSS_STAMP = $(CROSS_BUILD)/flags
CROSS_FLAGS_NOW = $(CROSS_CC) $(CROSS_CPPFLAGS) $(CROSS_CFLAGS) $(CROSS_LDFLAGS) $(CROSS_CASE)

.PHONY: cross cross-run cross-trace cross-host size cross-check-target cross-check-qemu
cross: $(CROSS_ELF)

cross-check-target:
	@if [ "$(TARGET)" != cortex-m ]; then \
	  echo "make: TARGET=$(TARGET) is not supported; port/bare/ has TARGET=cortex-m" >&2; exit 2; fi
	@command -v $(CROSS_CC) >/dev/null 2>&1 || { echo "make: $(CROSS_CC) is missing: \
	install it with: sudo apt-get install gcc-arm-none-eabi libnewlib-arm-none-eabi" >&2; exit 1; }
	@echo '#include <stdio.h>' | $(CROSS_CC) $(CROSS_ARCH) -E -x c - >/dev/null 2>&1 || { echo "make: \
	$(CROSS_CC) has no C library (newlib): install it with: sudo apt-get install libnewlib-arm-none-eabi" >&2; exit 1; }

$(CROSS_STAMP): cross-check-target
	@mkdir -p $(dir $@)
	@if [ "$$(cat $@ 2>/dev/null)" != "$(CROSS_FLAGS_NOW)" ]; then echo "$(CROSS_FLAGS_NOW)" >$@; fi

$(CROSS_CORE_OBJ): $(CROSS_BUILD)/src/%.o: src/%.c $(HEADERS) $(CROSS_STAMP)
	@mkdir -p $(dir $@)
	$(CROSS_CC) $(CROSS_CPPFLAGS) $(CROSS_CFLAGS) -c $< -o $@

$(CROSS_PORT_OBJ): $(CROSS_BUILD)/%.o: %.c $(HEADERS) port/bare/bare.h $(CROSS_STAMP)
	@mkdir -p $(dir $@)
	$(CROSS_CC) $(CROSS_CPPFLAGS) $(CROSS_CFLAGS) -c $< -o $@

# the case as a C table (port/bare/embed.awk)
$(CROSS_CASE_C): $(CROSS_CASE) port/bare/embed.awk $(CROSS_STAMP)
	@mkdir -p $(dir $@)
	LC_ALL=C awk -v name=$(CROSS_CASE) -f port/bare/embed.awk $(CROSS_CASE) >$@.tmp && mv $@.tmp $@

$(CROSS_BUILD)/case_text.o: $(CROSS_CASE_C) port/bare/bare.h
	$(CROSS_CC) $(CROSS_CPPFLAGS) $(CROSS_CFLAGS) -c $< -o $@

$(CROSS_ELF): $(CROSS_CORE_OBJ) $(CROSS_PORT_OBJ) $(CROSS_BUILD)/case_text.o $(CROSS_LDSCRIPT)
	$(CROSS_CC) $(CROSS_LDFLAGS) -o $@ $(CROSS_PORT_OBJ) $(CROSS_BUILD)/case_text.o $(CROSS_CORE_OBJ) $(CROSS_LDLIBS)
	$(CROSS_SIZE) $@

# The host side: the command and the trace tool (tests/tools/trace.c) of the same
# precision, built by this Makefile in its own folder.
cross-host:
	@$(MAKE) --no-print-directory PORT=posix FLOAT=$(CROSS_FLOAT) BUILD=$(CROSS_HOST) \
	  $(CROSS_HOST)/isph $(CROSS_HOST_TRACE)

# The trace tool of any host build: make BUILD=DIR [CC=... FLOAT=...] DIR/tests/trace
$(BUILD)/tests/trace: $(BUILD)/tests/trace.o $(BUILD)/tests/testutil.o $(LIB) $(PORT_OBJ)
	$(CC) $(ALL_CFLAGS) $(LDFLAGS) -o $@ $^ $(LDLIBS)

CROSS_RUN_ENV = QEMU="$(QEMU_SYSTEM_ARM) $(QEMU_FLAGS)" MACHINE="$(QEMU_MACHINE)" ELF="$(CROSS_ELF)" \
  HOST_ISPH="$(CROSS_HOST)/isph" HOST_TRACE="$(CROSS_HOST_TRACE)" CASE="$(CROSS_CASE)" \
  STEPS="$(CROSS_STEPS)" DIR="$(CROSS_BUILD)" TIMEOUT="$(CROSS_TIMEOUT)" FLOAT="$(CROSS_FLOAT)" SETS="$(CROSS_SETS)"

cross-check-qemu:
	@command -v $(QEMU_SYSTEM_ARM) >/dev/null 2>&1 || { echo "make: $(QEMU_SYSTEM_ARM) is missing: \
	install it with: sudo apt-get install qemu-system-arm" >&2; exit 1; }

cross-run: $(CROSS_ELF) cross-host cross-check-qemu
	@$(CROSS_RUN_ENV) sh port/bare/cross-run.sh run

cross-trace: $(CROSS_ELF) cross-host cross-check-qemu
	@$(CROSS_RUN_ENV) sh port/bare/cross-run.sh trace

# Small boards, float: the link may fill only 256 KiB or 1 MiB (a 4 KiB stack,
# a 4 KiB heap, no RAM files, the arena what is left less some slack), and
# cross-run checks a scene that fits: in 256 KiB the built-in dam break at
# dx = a/8 (128 fluid and 234 wall particles, 3 wall layers), in 1 MiB the
# built-in case itself (1358 particles), both with capacity.neighbours 24
# entries per fluid particle (the fluid rows' high-water is 22.1 per fluid
# particle; the wall rows keep their default), to time.end.
CROSS_SMALL_BOARD = CROSS_HEAP=4096 CROSS_STACK=4096 CROSS_RAM_FILE=1 CROSS_EXTRA_CFLAGS=-DISPH_BARE_RAM_FILES=0 \
  CROSS_STEPS=0
CROSS_A8_SETS = dx=0.01825 domain=-0.05475,-0.05475,0.63875,0.6 wall.1=-0.05475,-0.05475,0.63875,0 \
  wall.2=-0.05475,0,0,0.365 wall.3=0.584,0,0.63875,0.365 capacity.neighbours=24

.PHONY: cross-run-256k cross-run-1m
cross-run-256k:
	@$(MAKE) --no-print-directory cross-run FLOAT=1 $(CROSS_SMALL_BOARD) CROSS_DIR=build/$(TARGET)-256k \
	  CROSS_RAM=262144 CROSS_ARENA=240000 CROSS_SETS='$(CROSS_A8_SETS)'

cross-run-1m:
	@$(MAKE) --no-print-directory cross-run FLOAT=1 $(CROSS_SMALL_BOARD) CROSS_DIR=build/$(TARGET)-1m \
	  CROSS_RAM=1048576 CROSS_ARENA=1020000 CROSS_SETS='capacity.neighbours=24'

# Both precisions' images, then the figures (port/bare/size.sh).
size: cross-check-target cross-check-qemu
	@$(MAKE) --no-print-directory FLOAT=1 CROSS_BUILD=$(CROSS_DIR) cross >/dev/null
	@$(MAKE) --no-print-directory FLOAT=0 CROSS_BUILD=$(CROSS_DIR)-double cross >/dev/null
	@QEMU="$(QEMU_SYSTEM_ARM) $(QEMU_FLAGS)" MACHINE="$(QEMU_MACHINE)" SIZE="$(CROSS_SIZE)" NM="$(CROSS_NM)" \
	  CASE="$(CROSS_CASE)" sh port/bare/size.sh $(CROSS_DIR)/isph.elf $(CROSS_DIR)-double/isph.elf
