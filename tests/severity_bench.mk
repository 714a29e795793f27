# severity_bench.mk - the standard-pipeline benchmark (tests/bench/severity.sh).
$(BUILD)/bench/severity_bench: $(BUILD)/64/tests/bench/severity_bench.o $(LIB64)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) -o $@ $^ $(LDLIBS)
