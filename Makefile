# isph: plain Makefile, strict warnings (cJSON R_CFLAGS / Lua CWARNGCC style).
#
#   make            libisph.a and the isph command (gcc; make CC=clang for clang)
#   make run        build and run the default case (embedded-sized dam break)
#   make test       build and run every CMocka test (installs libcmocka-dev if root)
#   make bench      benchmarks (never part of make test)
#   make compare    the pressure-gradient operators compared (tests/compare.mk)
#   make FLOAT=1    single-precision build (ISPH_REAL_FLOAT=1)
#   make THREADS=1  OpenMP build (OMP_NUM_THREADS threads; the same bits as
#                   the serial build with any count: src/par.h)
#   make PORT=posix platform folder under port/ (posix, bare)
#   make install PREFIX=/usr/local DESTDIR=
#   make embed-check  the embedding example built against the installed library
#   make pictures   the README pictures, tests/measured/img/ (tests/pictures.mk)
#
# Build variants go to their own folder: BUILD=build/clang CC=clang, etc.

ifeq ($(origin CC),default)
CC = gcc
endif
AR ?= ar
PORT ?= posix
FLOAT ?= 0
THREADS ?= 0
OPT ?= -O2
BUILD ?= build
PREFIX ?= /usr/local
DESTDIR ?=

WARN = -std=c99 -pedantic -Wall -Wextra -Werror -Wshadow -Wstrict-prototypes \
       -Wmissing-prototypes -Wpointer-arith -Wcast-qual -Wundef
# No fused multiply-add contraction, never fast-math: same bits on every target.
FPFLAGS = -ffp-contract=off
# gcc on s390x evaluates float arithmetic in double under -std=c99
# (__FLT_EVAL_METHOD__ 1); keep float in float there, as on every other target.
ifneq ($(findstring s390,$(shell $(CC) -dumpmachine 2>/dev/null)),)
FPFLAGS += -fexcess-precision=fast
endif
# include/isph/ holds the public headers (installed), src/ the private ones of
# the library's modules: the library and the tests see both, the command line
# (src/cli/) only the public ones.
CPPFLAGS += -Iinclude -Iport -DISPH_REAL_FLOAT=$(FLOAT)
PRIVATE_CPPFLAGS = -Isrc
CFLAGS ?= $(OPT)
# THREADS=1: the parallel loops of src/par.h on OpenMP (compile and link);
# without it the build is plain C99 and those loops run serially.
ifeq ($(THREADS),1)
OMPFLAGS = -fopenmp
endif
ALL_CFLAGS = $(WARN) $(FPFLAGS) $(OMPFLAGS) $(CFLAGS) $(EXTRA_CFLAGS)
LDLIBS += -lm

CORE_SRC = $(sort $(wildcard src/*.c))
CORE_OBJ = $(patsubst src/%.c,$(BUILD)/src/%.o,$(CORE_SRC))
CLI_SRC = $(sort $(wildcard src/cli/*.c))
CLI_OBJ = $(patsubst src/%.c,$(BUILD)/src/%.o,$(CLI_SRC))
PORT_SRC = $(wildcard port/$(PORT)/*.c)
PORT_OBJ = $(patsubst port/%.c,$(BUILD)/port/%.o,$(PORT_SRC))
LIB = $(BUILD)/libisph.a
PORT_LIB = $(BUILD)/libisph_port.a
BIN = $(BUILD)/isph

# tests/ by kind: unit/ (one module on inputs built by hand), system/ (whole
# runs: failures, restarts, capacities, golden hashes), validation/ (against
# analytic solutions and experiments), bench/ (make bench), tools/ (the
# programs behind make hashes, compare, tradeoff, the step trace), support/
# (code the others share). Every program is built as $(BUILD)/tests/NAME.
# TEST_EXCLUDE=test_a test_b leaves those programs out of make test (the
# sanitizer build of .ci/run skips the long validations and runs their cases
# briefly through the command line instead)
TEST_KINDS = unit system validation
TEST_EXCLUDE ?=
TEST_NAMES = $(filter-out $(TEST_EXCLUDE),$(sort $(basename $(notdir $(wildcard $(TEST_KINDS:%=tests/%/test_*.c))))))
TEST_BIN = $(addprefix $(BUILD)/tests/,$(TEST_NAMES))
TEST_SUPPORT_OBJ = $(patsubst tests/support/%.c,$(BUILD)/tests/%.o,$(wildcard tests/support/*.c))
BENCH_BIN = $(patsubst tests/bench/%.c,$(BUILD)/tests/%,$(sort $(wildcard tests/bench/bench_*.c)))

DEFAULT_CASE = cases/dam_break.case
RUN_DIR = out/dam_break

.PHONY: all lib run sweep info test check-cmocka bench clean install hashes
.SECONDARY:
all: $(BIN)
lib: $(LIB)

HEADERS = $(wildcard include/isph/*.h src/*.h) port/port.h

$(BUILD)/src/%.o: src/%.c $(HEADERS)
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS) $(PRIVATE_CPPFLAGS) $(ALL_CFLAGS) -c $< -o $@

$(BUILD)/src/cli/%.o: src/cli/%.c $(HEADERS) src/cli/cli.h
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS) $(ALL_CFLAGS) -c $< -o $@

$(BUILD)/port/%.o: port/%.c port/port.h
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS) $(ALL_CFLAGS) -c $< -o $@

$(LIB): $(CORE_OBJ)
	@rm -f $@
	$(AR) rcs $@ $^

$(PORT_LIB): $(PORT_OBJ)
	@rm -f $@
	$(AR) rcs $@ $^

$(BIN): $(CLI_OBJ) $(LIB) $(PORT_OBJ)
	$(CC) $(ALL_CFLAGS) $(LDFLAGS) -o $@ $(CLI_OBJ) $(PORT_OBJ) $(LIB) $(LDLIBS)

run: $(BIN)
	@mkdir -p $(RUN_DIR)
	$(BIN) run $(DEFAULT_CASE) -o $(RUN_DIR)

# make sweep CASE=cases/x.case PLAN=plan.txt [SWEEP_DIR=out/sweep] [JOBS=N] [SSHLOGINFILE=hosts]:
# one run per line of PLAN (case keys as --set takes them), through GNU parallel when JOBS > 1 or
# SSHLOGINFILE is given (tests/tools/sweep.sh --help); DIR/sweep.csv collects them in plan order.
SWEEP_DIR ?= out/sweep
JOBS ?= 1
SSHLOGINFILE ?=
sweep: $(BIN)
	@test -n "$(CASE)" && test -n "$(PLAN)" || { echo "make sweep: give CASE=cases/NAME.case and PLAN=FILE (one run per line of KEY=VALUE ...)" >&2; exit 2; }
	tests/tools/sweep.sh --isph $(BIN) --jobs $(JOBS) $(if $(SSHLOGINFILE),--sshloginfile $(SSHLOGINFILE)) $(CASE) $(PLAN) $(SWEEP_DIR)

info: $(BIN)
	$(BIN) info $(DEFAULT_CASE)

# ---- tests (CMocka) ---------------------------------------------------------
CMOCKA_CFLAGS ?=
CMOCKA_LIBS ?= -lcmocka

check-cmocka:
	@if ! printf '#include <stdarg.h>\n#include <stddef.h>\n#include <stdint.h>\n#include <setjmp.h>\n#include <cmocka.h>\nint main(void){return 0;}\n' \
	    | $(CC) $(CMOCKA_CFLAGS) -x c - -o /dev/null $(CMOCKA_LIBS) 2>/dev/null; then \
	  if [ "$$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then \
	    echo "make: libcmocka-dev is missing; installing it with apt-get"; \
	    (apt-get install -y -q libcmocka-dev || (apt-get update -q && apt-get install -y -q libcmocka-dev)) >/dev/null; \
	  else \
	    echo "make: the tests need CMocka. Install it with: sudo apt-get install libcmocka-dev" >&2; exit 1; \
	  fi; \
	fi

# The tests see the library's private headers; only the test programs need
# CMocka (so a cross build of the tools needs nothing else installed).
TEST_CPPFLAGS = $(CPPFLAGS) $(PRIVATE_CPPFLAGS) -Itests/support
TEST_HEADERS = $(HEADERS) $(wildcard tests/support/*.h)

define compile_test
	@mkdir -p $(dir $@)
	$(CC) $(TEST_CPPFLAGS) $(1) $(ALL_CFLAGS) -c $< -o $@
endef

$(BUILD)/tests/%.o: tests/unit/%.c $(TEST_HEADERS) | check-cmocka
	$(call compile_test,$(CMOCKA_CFLAGS))
$(BUILD)/tests/%.o: tests/system/%.c $(TEST_HEADERS) | check-cmocka
	$(call compile_test,$(CMOCKA_CFLAGS))
$(BUILD)/tests/%.o: tests/validation/%.c $(TEST_HEADERS) | check-cmocka
	$(call compile_test,$(CMOCKA_CFLAGS))
$(BUILD)/tests/%.o: tests/support/%.c $(TEST_HEADERS)
	$(call compile_test,)
$(BUILD)/tests/%.o: tests/tools/%.c $(TEST_HEADERS)
	$(call compile_test,)
$(BUILD)/tests/%.o: tests/bench/%.c $(TEST_HEADERS)
	$(call compile_test,)

$(BUILD)/tests/test_%: $(BUILD)/tests/test_%.o $(TEST_SUPPORT_OBJ) $(LIB)
	$(CC) $(ALL_CFLAGS) $(LDFLAGS) -o $@ $^ $(CMOCKA_LIBS) $(LDLIBS)

$(BUILD)/tests/bench_%: $(BUILD)/tests/bench_%.o $(BUILD)/tests/testutil.o $(LIB) $(PORT_OBJ)
	$(CC) $(ALL_CFLAGS) $(LDFLAGS) -o $@ $^ $(LDLIBS)

# Every test binary runs from the project root (they read cases/), each into
# its own log, as many at once as make -j allows; the logs are then printed in
# order and the run stops with a non-zero status if any test failed, after
# running them all.
TEST_LOG = $(addsuffix .log,$(TEST_BIN))
test: check-cmocka $(TEST_BIN) $(BIN)
	@rm -f $(TEST_LOG) $(addsuffix .failed,$(TEST_BIN))
	@$(MAKE) --no-print-directory -k $(TEST_LOG)
	@failed=0; for t in $(TEST_BIN); do \
	  echo "== $$t"; cat $$t.log; \
	  if [ -e $$t.failed ]; then failed=$$((failed + 1)); fi; \
	done; \
	if [ $$failed -ne 0 ]; then echo "make test: $$failed test program(s) failed"; exit 1; fi; \
	echo "make test: all $(words $(TEST_BIN)) test programs passed"

$(BUILD)/tests/%.log: $(BUILD)/tests/%
	@$(TEST_WRAP) $< > $@ 2>&1 || touch $<.failed

bench: $(BENCH_BIN) $(BIN)
	@for b in $(BENCH_BIN); do echo "== $$b"; $$b || exit 1; done

clean:
	rm -rf build out

# The public headers only (include/isph/, and the port interface as
# isph/port.h), the library and the port of this build (libisph_port.a).
install: $(BIN) $(LIB) $(PORT_LIB)
	install -d $(DESTDIR)$(PREFIX)/bin $(DESTDIR)$(PREFIX)/lib $(DESTDIR)$(PREFIX)/include/isph
	install -m 755 $(BIN) $(DESTDIR)$(PREFIX)/bin/isph
	install -m 644 $(LIB) $(DESTDIR)$(PREFIX)/lib/libisph.a
	install -m 644 $(PORT_LIB) $(DESTDIR)$(PREFIX)/lib/libisph_port.a
	install -m 644 include/isph/*.h $(DESTDIR)$(PREFIX)/include/isph/
	install -m 644 port/port.h $(DESTDIR)$(PREFIX)/include/isph/port.h

# make embed-check: make install into $(BUILD)/embed/root, build
# tests/tools/embed_example.c with that tree's headers and libraries only
# (the build's own -D switches, FLOAT and EXTRA_CFLAGS, as an embedder of it
# would pass them), run it on EMBED_CASE for EMBED_STEPS steps, and check
# that it prints what isph fingerprint prints.
EMBED_DIR = $(BUILD)/embed
EMBED_CASE ?= cases/dam_break_small.case
EMBED_STEPS ?= 20
.PHONY: embed-check
embed-check: $(BIN) $(LIB) $(PORT_LIB)
	@rm -rf $(EMBED_DIR) && mkdir -p $(EMBED_DIR)
	@$(MAKE) --no-print-directory install DESTDIR=$(abspath $(EMBED_DIR))/root PREFIX=/usr >/dev/null
	@ls $(EMBED_DIR)/root/usr/include/isph | sed 's/^/embed-check: installed isph\//'
	$(CC) -DISPH_REAL_FLOAT=$(FLOAT) $(ALL_CFLAGS) -I$(EMBED_DIR)/root/usr/include tests/tools/embed_example.c \
	  $(LDFLAGS) -L$(EMBED_DIR)/root/usr/lib -lisph -lisph_port -lm -o $(EMBED_DIR)/embed_example
	$(TEST_WRAP) $(EMBED_DIR)/embed_example $(EMBED_CASE) time.max_steps=$(EMBED_STEPS) > $(EMBED_DIR)/example.out
	$(TEST_WRAP) $(BIN) fingerprint $(EMBED_CASE) --steps $(EMBED_STEPS) > $(EMBED_DIR)/isph.out
	@cmp $(EMBED_DIR)/example.out $(EMBED_DIR)/isph.out && \
	  echo "embed-check: the installed library's example prints what isph fingerprint prints: $$(cat $(EMBED_DIR)/isph.out)"

# ---- regression fingerprints ------------------------------------------------
# tests/tools/fingerprint.c prints "name hash" lines (no CMocka, so a cross
# build runs it under qemu).
FINGERPRINT = $(BUILD)/tests/fingerprint
FINGERPRINT_OBJ = $(BUILD)/tests/fingerprint.o $(BUILD)/tests/problems.o $(BUILD)/tests/testutil.o $(BUILD)/tests/regress.o

$(FINGERPRINT): $(FINGERPRINT_OBJ) $(LIB) $(PORT_OBJ)
	$(CC) $(ALL_CFLAGS) $(LDFLAGS) -o $@ $^ $(LDLIBS)

hashes: $(FINGERPRINT)
	@$(TEST_WRAP) $(FINGERPRINT)

# ---- targets kept beside their code -----------------------------------------
# port/bare/bare.mk: make cross TARGET=cortex-m, make cross-run, make size
# tests/fuzz.mk:     make fuzz FUZZ_SECONDS=N, make memcheck
# tests/compare.mk:  make compare (the pressure-gradient operators on three scenes, one table)
# tests/tradeoff.mk: make tradeoff (speed/accuracy study), make bench-models
# tests/pictures.mk: make pictures (the frames, animation and plots in tests/measured/img/)
# tests/dambreak.mk: make bench-dambreak (the compact PPE's preconditioners on the dam break at three sizes)
# tests/memory.mk:   make neighbours (the neighbour rows' high-water marks of a run)
-include port/bare/bare.mk
-include tests/fuzz.mk
-include tests/compare.mk
-include tests/tradeoff.mk
-include tests/memory.mk
-include tests/pictures.mk
-include tests/dambreak.mk
