# tests/compare.mk: the pressure-gradient operators compared (included by the top Makefile).
#
#   make compare          every operator of solver.pressure_gradient on cases/stratified_rest.case,
#                         cases/lock_exchange.case and cases/momentum_tank.case (tests/tools/compare.c);
#                         writes $(COMPARE_OUT)/compare.csv, compare.md (the same table in Markdown)
#                         and series_<case>_<operator>.csv, one row per step. About 6 minutes.
#   make compare-notes    make compare, then put compare.md into tests/measured/operators.md between
#                         the <!-- compare:begin --> and <!-- compare:end --> lines
#
# The variables (seconds of simulated time unless said):
#   COMPARE_STRAT_END=4     stratified tank: run length
#   COMPARE_STRAT_SETTLE=1.5  spurious speed over the steps ending at t >= this (the case settles until 1 s)
#   COMPARE_LOCK_END=8      lock exchange: longest run (it stops once the front is COMPARE_LOCK_TO H past the gate)
#   COMPARE_LOCK_FROM=1 COMPARE_LOCK_TO=3   slumping window, in depths H past the gate
#   COMPARE_MOM_END=4       momentum box: run length
#   COMPARE_BUDGET=300      wall-clock seconds per run before it is stopped (recorded as timeout)
#   COMPARE_OPS=a,b         only these operators (default: all); COMPARE_SCENES=strat,lock,lid,mom
#   COMPARE_SETS='k=v ...'  case keys for every run (e.g. 'dx=0.005')
COMPARE_OUT ?= $(BUILD)/compare
COMPARE_STRAT_END ?= 4
COMPARE_STRAT_SETTLE ?= 1.5
COMPARE_LOCK_END ?= 8
COMPARE_LOCK_FROM ?= 1
COMPARE_LOCK_TO ?= 3
COMPARE_MOM_END ?= 4
COMPARE_BUDGET ?= 300
COMPARE_OPS ?=
COMPARE_SCENES ?= strat,lock,lid,mom
COMPARE_SETS ?=
COMPARE = $(BUILD)/tests/compare
COMPARE_OBJ = $(BUILD)/tests/compare.o $(BUILD)/tests/compare_metrics.o

.PHONY: compare compare-notes

$(COMPARE): $(COMPARE_OBJ) $(BUILD)/tests/testutil.o $(LIB) $(PORT_OBJ)
	$(CC) $(ALL_CFLAGS) $(LDFLAGS) -o $@ $^ $(LDLIBS)

compare: $(COMPARE)
	@mkdir -p $(COMPARE_OUT)
	$(COMPARE) --out $(COMPARE_OUT) --scenes $(COMPARE_SCENES) $(if $(COMPARE_OPS),--ops $(COMPARE_OPS)) \
	  --strat-end $(COMPARE_STRAT_END) --strat-settle $(COMPARE_STRAT_SETTLE) \
	  --lock-end $(COMPARE_LOCK_END) --lock-window $(COMPARE_LOCK_FROM) $(COMPARE_LOCK_TO) \
	  --mom-end $(COMPARE_MOM_END) --budget $(COMPARE_BUDGET) $(foreach s,$(COMPARE_SETS),--set $(s))
	@cat $(COMPARE_OUT)/compare.md

COMPARE_NOTE = tests/measured/operators.md

compare-notes: compare
	@grep -q '^<!-- compare:begin -->' $(COMPARE_NOTE) && grep -q '^<!-- compare:end -->' $(COMPARE_NOTE) || \
	  { echo "make compare-notes: $(COMPARE_NOTE) lacks the compare:begin/end markers"; exit 1; }
	@awk -v table=$(COMPARE_OUT)/compare.md ' \
	  /^<!-- compare:end -->/ { skip = 0 } \
	  !skip { print } \
	  /^<!-- compare:begin -->/ { while ((getline line < table) > 0) print line; skip = 1 }' \
	  $(COMPARE_NOTE) > $(COMPARE_NOTE).tmp && mv $(COMPARE_NOTE).tmp $(COMPARE_NOTE)
	@echo "make compare-notes: the table of $(COMPARE_NOTE) replaced by $(COMPARE_OUT)/compare.md"
