# tests/memory.mk: the neighbour rows' high-water marks (included by the top Makefile).
#
#   make neighbours NEIGHBOURS_CASE=cases/dam_break.case NEIGHBOURS_STEPS=100000 [NEIGHBOURS_SETS='KEY=VALUE ...']
#                         runs the case (to time.end, or that many steps) with a pool large enough and
#                         prints the most entries its fluid rows took per fluid particle, against
#                         pi (R/dx)^2, and its wall rows per wall particle, with the longest rows
#                         (tests/tools/neighbours.c; the figures of tests/measured/memory.md).
NEIGHBOURS_CASE ?= $(DEFAULT_CASE)
NEIGHBOURS_STEPS ?= 100000
NEIGHBOURS_SETS ?=
NEIGHBOURS_BIN = $(BUILD)/tests/neighbours

.PHONY: neighbours

$(NEIGHBOURS_BIN): $(BUILD)/tests/neighbours.o $(BUILD)/tests/testutil.o $(LIB) $(PORT_OBJ)
	$(CC) $(ALL_CFLAGS) $(LDFLAGS) -o $@ $^ $(LDLIBS)

neighbours: $(NEIGHBOURS_BIN)
	$(NEIGHBOURS_BIN) $(NEIGHBOURS_CASE) $(NEIGHBOURS_STEPS) $(NEIGHBOURS_SETS)
