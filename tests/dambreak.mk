# tests/dambreak.mk: the dam-break speed benchmark (included by the top Makefile).
#
#   make bench-dambreak   the CG preconditioners of both projections on the dam break of
#                         cases/dam_break.case at 40, 105 and 210 particles across the column
#                         (4358, 25056 and 94188 particles) for 0.25, 0.05 and 0.01 s of simulated
#                         time: first the compact PPE (solver.projection = compact) with the AMG
#                         and the previous default SSOR, then the case's own exact projection (rows
#                         x-amg, x-jacobi: its default AMG on the compact surrogate and the previous
#                         Jacobi CG), in the same run: particles, steps, CG iterations per step,
#                         wall s per simulated second, us per particle-step, arena bytes per
#                         particle and the ratios. A few minutes of cpu (the finest scene runs 36
#                         steps only). DAMBREAK_ARGS passes options (tests/bench/dambreak_bench.c),
#                         e.g. DAMBREAK_ARGS="--sizes 40,105 --until 0.25" or "--pc amg,ssor,jacobi",
#                         "--exact-pc amg,ssor,jacobi", "--exact 0" (no exact-projection rows) or
#                         "--restart FRAME.bin" (one size).
DAMBREAK_ARGS ?=
DAMBREAK_BIN = $(BUILD)/tests/dambreak_bench

.PHONY: bench-dambreak

$(DAMBREAK_BIN): $(BUILD)/tests/dambreak_bench.o $(BUILD)/tests/testutil.o $(LIB) $(PORT_OBJ)
	$(CC) $(ALL_CFLAGS) $(LDFLAGS) -o $@ $^ $(LDLIBS)

bench-dambreak: $(DAMBREAK_BIN)
	$(DAMBREAK_BIN) $(DAMBREAK_ARGS)
