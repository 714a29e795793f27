# tests/cli/cli.mk - the CLI tests' helper: png_stat counts pixels in a box
# of a PNG screenshot (report_test.sh checks every report's plots with it).
PNG_STAT := $(BUILD)/tests/cli/png_stat
all: $(PNG_STAT)
$(PNG_STAT): tests/cli/png_stat.c
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) -std=c11 $(WARN) -o $@ $<
