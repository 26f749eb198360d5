# tests/tradeoff.mk: the speed/accuracy study (included by the top Makefile).
#
#   make tradeoff              Poiseuille, Taylor-Green, hydrostatic tank and dam break at several
#                              resolutions, CG tolerances, kernels and time-step factors; writes
#                              TRADEOFF_DIR/tradeoff.csv, tradeoff.svg and recommended.md and prints
#                              the convergence slopes and the recommended-settings table (about 12 min
#                              on the 2-core development machine; TRADEOFF_ARGS=--quick for a check)
#   make tradeoff-notes        make tradeoff, then copy tradeoff.csv and tradeoff.svg into tests/measured/
#                              and put recommended.md into tests/measured/tradeoff.md between the
#                              <!-- tradeoff:begin --> and <!-- tradeoff:end --> lines
TRADEOFF_DIR ?= out/tradeoff
TRADEOFF_ARGS ?=
TRADEOFF_BIN = $(BUILD)/tests/tradeoff
TRADEOFF_OBJ = $(BUILD)/tests/tradeoff.o $(BUILD)/tests/tradeoff_cases.o $(BUILD)/tests/svgplot.o

.PHONY: tradeoff tradeoff-notes

$(TRADEOFF_BIN): $(TRADEOFF_OBJ) $(BUILD)/tests/testutil.o $(LIB) $(PORT_OBJ)
	$(CC) $(ALL_CFLAGS) $(LDFLAGS) -o $@ $^ $(LDLIBS)

# JOBS=N (N > 1) or SSHLOGINFILE=FILE: the runs through GNU parallel (--list / --one / --collect)
tradeoff: $(TRADEOFF_BIN)
ifneq ($(filter-out 1,$(JOBS))$(SSHLOGINFILE),)
	$(TRADEOFF_BIN) -o $(TRADEOFF_DIR) $(TRADEOFF_ARGS) --list | parallel --will-cite --halt never -j $(JOBS) \
	  $(if $(SSHLOGINFILE),--sshloginfile $(SSHLOGINFILE) --workdir $(CURDIR)) --colsep ' ' \
	  $(TRADEOFF_BIN) -o $(TRADEOFF_DIR) $(TRADEOFF_ARGS) --one {1} {2}
	$(TRADEOFF_BIN) -o $(TRADEOFF_DIR) $(TRADEOFF_ARGS) --collect
else
	$(TRADEOFF_BIN) -o $(TRADEOFF_DIR) $(TRADEOFF_ARGS)
endif

TRADEOFF_NOTE = tests/measured/tradeoff.md

tradeoff-notes: tradeoff
	@grep -q '^<!-- tradeoff:begin -->' $(TRADEOFF_NOTE) && grep -q '^<!-- tradeoff:end -->' $(TRADEOFF_NOTE) || \
	  { echo "make tradeoff-notes: $(TRADEOFF_NOTE) lacks the tradeoff:begin/end markers"; exit 1; }
	@awk -v table=$(TRADEOFF_DIR)/recommended.md ' \
	  /^<!-- tradeoff:end -->/ { skip = 0 } \
	  !skip { print } \
	  /^<!-- tradeoff:begin -->/ { while ((getline line < table) > 0) if (line != "") print line; skip = 1 }' \
	  $(TRADEOFF_NOTE) > $(TRADEOFF_NOTE).tmp && mv $(TRADEOFF_NOTE).tmp $(TRADEOFF_NOTE)
	cp $(TRADEOFF_DIR)/tradeoff.csv $(TRADEOFF_DIR)/tradeoff.svg tests/measured/
	@echo "make tradeoff-notes: $(TRADEOFF_NOTE), tests/measured/tradeoff.csv and tradeoff.svg from $(TRADEOFF_DIR)"

# ---- pay only for what the scene uses ----------------------------------------
#   make bench-models          the single-fluid dam break (300 steps) in this build and in one with the
#                              multifluid, SPS and porous models compiled out (BUILD_NOMODELS), run
#                              alternately BENCH_MODELS_RUNS times each; prints both medians, their ratio
#                              and both fingerprints (which must be equal)
BUILD_NOMODELS ?= $(BUILD)/nomodels
BENCH_MODELS_RUNS ?= 7
NOMODELS_FLAGS = -DISPH_WITH_MULTIFLUID=0 -DISPH_WITH_SPS=0 -DISPH_WITH_POROUS=0

.PHONY: bench-models
bench-models: $(BUILD)/tests/bench_models
	@$(MAKE) --no-print-directory BUILD=$(BUILD_NOMODELS) EXTRA_CFLAGS="$(EXTRA_CFLAGS) $(NOMODELS_FLAGS)" \
	  $(BUILD_NOMODELS)/tests/bench_models >/dev/null
	@for r in $$(seq $(BENCH_MODELS_RUNS)); do \
	  echo "full $$($(BUILD)/tests/bench_models)"; echo "nomodels $$($(BUILD_NOMODELS)/tests/bench_models)"; \
	done | awk '{ t[$$1, ++n[$$1]] = $$2; h[$$1] = $$3; print } \
	  function med(b, k, i, j, a, x) { k = n[b]; for (i = 1; i <= k; i++) a[i] = t[b, i]; \
	    for (i = 2; i <= k; i++) { x = a[i]; for (j = i - 1; j >= 1 && a[j] > x; j--) a[j + 1] = a[j]; a[j + 1] = x } \
	    return k % 2 ? a[(k + 1) / 2] : (a[k / 2] + a[k / 2 + 1]) / 2 } \
	  END { f = med("full"); o = med("nomodels"); \
	    printf "median full build %.3f s, models compiled out %.3f s: ratio full / compiled-out %.3f; fingerprints %s\n", \
	      f, o, f / o, h["full"] == h["nomodels"] ? "equal" : "DIFFER"; if (h["full"] != h["nomodels"]) exit 1 }'
