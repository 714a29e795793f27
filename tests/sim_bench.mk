# sim_bench.mk - the model-evaluation benchmark (tests/bench/sim.sh).
$(BUILD)/bench/sim_bench: $(BUILD)/64/tests/bench/sim_bench.o $(LIB64)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) -o $@ $^ $(LDLIBS)
