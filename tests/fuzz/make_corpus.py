#!/usr/bin/env python3
"""make_corpus.py - write the seed corpus tests/fuzz/corpus/NAME/ (committed).

Valid inputs of every reader (so the fuzzer starts past the headers), a few
typical refusals, the model files of the CLI tests, and logger streams with a
crash pulse, faults and special values (format: tests/fuzz/fuzz_logger.c).
Run from the top of the tree: python3 tests/fuzz/make_corpus.py
"""
import math, os, re, struct

SEP = b"\n--8<--\n"
OUT = "tests/fuzz/corpus"


def put(name, data):
    path = os.path.join(OUT, name)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())


def pulse(i, n=20):
    return -10.0 * math.sin(math.pi * i / (n - 1))

# ---- CSV ----
rows = "".join("%.4f,%.6f\n" % (-0.001 + 1e-4 * i, pulse(i)) for i in range(20))
put("record_csv/one_axis.csv", "time_s,accel_g\n" + rows)
put("record_csv/bom_crlf.csv", "\ufefftime_s , Accel_G\r\n" + rows.replace("\n", "\r\n"))
put("record_csv/comments.csv", "# exported\n\n# by hand\ntime_s,accel_g\n" + rows + "\n\n")
put("record_csv/three_axis.csv", "time_s,accel_g,ay_g,az_g\n" +
    "".join("%.4f,%.6f,%.3f,%.3f\n" % (1e-4 * i, pulse(i), 0.1 * i, -0.2) for i in range(20)))
put("record_csv/yaw.csv", "time_s,accel_g,ay_g,az_g,yaw_dps\n" +
    "".join("%g,%g,0,0,%g\n" % (1e-3 * i, pulse(i), 2.5 * i) for i in range(12)))
put("record_csv/irregular.csv", "time_s,accel_g\n0,0\n0.001,1\n0.003,2\n" + "".join("%g,0\n" % (0.004 + 1e-3 * i) for i in range(10)))
put("record_csv/nan.csv", "time_s,accel_g\n" + rows.replace("-10.000000", "nan"))
put("record_csv/drift.csv", "time_s,accel_g\n" + "".join("%.6f,0\n" % (i * 1e-3 * (1 + 5e-5 * i)) for i in range(200)))

# ---- EV5 ----
def ev5_head(rows_, title="SMALL", clsspd="57.09"):
    return ("----- EV5 -----\n----- TEST -----\nV5|%s|a|b|c|d|e|f|g|h|i|j|k|l|%s|0\n"
            "----- VEHICLE -----\n1|16|03|2018|M|4S|V|4CIF|2.5|AF|1719|1514\n"
            "----- INSTRUMENTATION -----\n%s----- END -----\n" % (title, clsspd, rows_))


def ev5_row(curno, axis, nfp=0, nlp=19, delt=100, loc="FLLR", units="G'S", vehno=1):
    return "%d|%d|AC|NA|%s|%s|SEC|%s|2800|X|X|800|21|57.09|%d|%d|%d|AM|P|SENSOR\n" % (
        vehno, curno, loc, axis, units, nfp, nlp, delt)


def ev5_curve(nfp=0, n=20, delt=100, scale=1.0):
    return "".join("%.6f\t%.6f\n" % ((nfp + i) * delt * 1e-6, scale * pulse(i, n)) for i in range(n))

one = ev5_head(ev5_row(1, "XG"))
put("record_ev5/one_axis", b"E" + one.encode() + SEP + ev5_curve().encode())
put("record_ev5/by_curve", b"1" + one.encode() + SEP + ev5_curve().encode())
three = ev5_head(ev5_row(1, "XG", -5, 14) + ev5_row(2, "YG", -5, 14) + ev5_row(3, "ZG", -5, 14))
put("record_ev5/three_axis", b"E" + three.encode() + SEP + ev5_curve(-5).encode() + SEP +
    ev5_curve(-5, scale=0.1).encode() + SEP + ev5_curve(-5, scale=-0.2).encode())
si = ev5_head(ev5_row(2, "YG") + ev5_row(1, "XG", units="M/S**2"), clsspd="0")
put("record_ev5/si_units", b"E" + si.encode() + SEP + ev5_curve(scale=9.80665).encode() + SEP + ev5_curve().encode())
put("record_ev5/count_mismatch", b"E" + ev5_head(ev5_row(1, "XG", nlp=24)).encode() + SEP + ev5_curve().encode())
with open("tests/data/nhtsa-10146/v10146.EV5", "rb") as f:
    shipped = f.read().replace(b"|93|", b"|1|").replace(b"|-500|2999|", b"|-5|14|")
put("record_ev5/shipped_header", b"E" + shipped + SEP + ev5_curve(-5).encode())

# ---- ISO-MME ----
mme = "Data format edition number  :1.6\nLaboratory test ref. number :T\nMass test object 1          :1500 kg\nVelocity test object 1      :15.0\n"
chn = ("Instrumentation standard    :ISO 6487\nNumber of channels          :4\n"
       "Name of channel 001         :10VEHCCG0000ACXP / x\nName of channel 002         :10VEHCCG0000ACYP / y\n"
       "Name of channel 003         :10VEHCCG0000ACZP / z\nName of channel 004         :11HEAD0000H3ACXP / head\n")


def mme_chan(unit="g", n=12, scale=1.0):
    return ("Name of the channel         :test\nLaboratory channel code     :NOVALUE\nUnit                        :%s\n"
            "Sampling interval           :0.0001\nTime of first sample        :-0.001\nNumber of samples           :%d\n"
            "Time axis                   :implicit\n" % (unit, n) +
            "".join("%.9g\n" % (scale * pulse(i, n)) for i in range(n)))

put("record_mme/folder", b"D" + SEP.join(s.encode() for s in (mme, chn, mme_chan(), mme_chan(scale=0.1), mme_chan("m/s**2", scale=9.8))))
put("record_mme/mme_file", b"F" + SEP.join(s.encode() for s in (mme.replace("15.0", "54 km/h"), chn.replace("ACYP", "ACQP"), mme_chan())))
put("record_mme/bad_unit", b"D" + SEP.join(s.encode() for s in (mme, chn, mme_chan("furlong"))))

# whole tests: the set-up sections, a failed channel with its valid time, occupant and barrier rows
whole = ev5_head(ev5_row(1, "XG").replace("|AM|P|SENSOR", "|CF|P|SILL X: No valid data after 1.5 ms") +
                 ev5_row(2, "XG") + ev5_row(3, "XL").replace("|NA|FLLR|", "|01|HDCG|") +
                 ev5_row(4, "XG", units="NWT", vehno=0).replace("|AC|", "|LC|"))
whole = whole.replace("----- INSTRUMENTATION", "----- BARRIER -----\nR|LCB|0|0|LOAD CELL BARRIER\n----- INSTRUMENTATION")
whole = whole.replace("|f|g|h|", "|f|VTB|h|", 1)   # TSTCFN, field 9
curves = SEP.join(ev5_curve(scale=s).encode() for s in (1.0, 0.5, 3.0))
put("record_ev5/whole_test", b"E" + whole.encode() + SEP + curves)
put("record_ev5/whole_set", b"S" + whole.encode() + SEP + curves)
put("record_ev5/bom_crlf", b"E" + ("\ufeff" + one).replace("\n", "\r\n").encode() + SEP + ("\ufeff" + ev5_curve()).encode())

# ---- CSV as labs write it ----
put("record_csv/named_units.csv", "# lab\nTime (s),ACXD (g),Temp (C)\n" + rows.replace("\n", ",20\n"))
put("record_csv/semicolon.csv", "Zeit [ms];a [m/s^2]\n" + "".join("%s;%s\n" % (("%.1f" % (0.1 * i)).replace(".", ","),
                                 ("%.5f" % (9.80665 * pulse(i))).replace(".", ",")) for i in range(20)))
put("record_csv/tabs.csv", "t_s\taccel_g\n" + rows.replace(",", "\t"))
put("record_csv/subnormal.csv", "time_s,accel_g\n" + rows.replace("-10.000000", "4.9e-324"))
put("record_csv/nul.csv", b"time_s,accel_g\n0,0\n0.0001,1\0junk\n")

# ISO-MME as other tools write it: an explicit time channel, NOVALUE, a failed channel, mph
chn_t = ("Number of channels\t:3\r\nName of channel 001\t:10TIRS000000TI00 / time\r\n"
         "Name of channel 002\t:10VEHC000000AC10 / x\r\nName of channel 003\t:10SILL000000ACX0 / sill\r\n")
time_ch = "Unit :s\nNumber of samples :12\n" + "".join("%.4f\n" % (-0.001 + 1e-4 * i) for i in range(12))
x_ch = ("Reference channel :explicit\nReference channel name :10TIRS000000TI00\nUnit :m/(s*s)\nNumber of samples :12\n"
        "Data status :ok\n" + "".join("NOVALUE\n" if i in (4, 5) else "%.6f\n" % (9.8 * pulse(i, 12)) for i in range(12)))
sill = ("Unit :G\nSampling interval :0.0001\nNumber of samples :12\nData status :channel failed\n"
        "Comments :No valid data after 1 ms\n" + "1\n" * 12)
mme_v = "\ufeffNumber of test objects :2\nType of the test :car to car\nMass test object 1 :1500 kg\nVelocity test object 1 :31 mph\nMass test object 2 :1200\n"
put("record_mme/variants", b"D" + SEP.join(s.encode() for s in (mme_v, chn_t, time_ch, x_ch, sill)))
put("record_mme/variants_set", b"S" + SEP.join(s.encode() for s in (mme_v, chn_t, time_ch, x_ch, sill)))

# ---- model files: every model of the CLI tests and test_model_file.c ----
k = 0
for script in ("tests/cli/simulate_test.sh", "tests/cli/fit_test.sh"):
    with open(script) as f:
        text = f.read()
    for body in re.findall(r"<<'M'\n(.*?)\nM\n", text, re.S):
        if body.lstrip().startswith(("#", "model")):
            k += 1
            put("model_file/%s_%d.model" % (os.path.basename(script)[:-3], k), body + "\n")
put("model_file/comments.model", "# c\n\n  model = msd1 # kind\nmass_kg=873\nk = 3.2154e5\n c = 33.5\t\nv0_kmh = 35\n")
put("model_file/duplicate.model", "model = msd1\nmass_kg = 873\nmass_kg = 874\n")
put("model_file/bom.model", "\ufeffmodel = msd1\nmass_kg = 873\nk = 3.2154e5\nc = 33.5\nv0_kmh = 35\n")
put("model_file/out_of_range.model", "model = msd1\nmass_kg = 873\nk = 1e30\nc = 33.5\nv0_kmh = 35\n")

# ---- logger streams ----
def stream(rate=0, axes=1, v0=1, rng=0, body=()):
    out = bytes([rate, axes, v0, rng])
    for flags, rep, vals in body:
        out += bytes([flags, rep]) + b"".join(struct.pack("<H", v & 0xFFFF) for v in vals[:max(axes & 3, 1)])
    return out


def g(a):
    return int(round(a / 0.05))

quiet = [(0, 199, [0, 0, 0])]
crash = [(0, 3, [g(-20 * math.sin(math.pi * i / 250)), g(2 * math.sin(math.pi * i / 250)), 0]) for i in range(250)]
tail = [(0, 255, [0, 0, 0])] * 12
put("logger/crash_1axis", stream(body=quiet + crash + tail))
put("logger/crash_3axis", stream(axes=3, body=quiet + crash + tail))
put("logger/crash_no_v0", stream(v0=0, body=quiet + crash + tail))
faulty = list(crash)
for i in range(0, 250, 25):
    faulty[i] = (1 if i % 50 else 2, 0, [0x7FF0 + (i // 25) % 16, 0x7FF1, 0x7FF5])
put("logger/crash_faults", stream(axes=3, body=quiet + faulty + tail))
put("logger/specials", stream(axes=3, body=[(f, 1, [0x7FF0 + j, 0x7FFF - j, g(j)]) for j, f in enumerate(range(0, 256, 16))] + tail[:3]))
put("logger/two_events", stream(rate=1, body=quiet + crash + tail + crash + tail))
put("logger/refused_axes", stream(axes=2, body=quiet))
put("logger/slow_rate", stream(rate=5, body=quiet + crash[:50]))
# the contact switch on (axes byte bit 2), closing (flag bit 2) 2 ms before the pulse, and a stray
# closing 150 ms before a second one (not that impact's)
closing = [(4, 0, [0, 0, 0]), (0, 19, [0, 0, 0])]
put("logger/crash_contact", stream(axes=1 | 4, body=quiet + closing + crash + tail))
put("logger/contact_early", stream(axes=3 | 4, body=quiet + closing + [(0, 255, [0, 0, 0])] * 6 + crash + tail))

# ---- regressions (bugs found by fuzzing, fixed) ----
# EV5 NLP / VEHNO beyond the integer range: undefined conversion (UBSan)
put("record_ev5/huge_indices", b"E" + ev5_head(ev5_row(1, "XG", nlp=10**30)).encode() + SEP + ev5_curve().encode())
put("record_ev5/huge_vehno", b"E" + ev5_head(ev5_row(1, "XG").replace("1|1|", "1e20|1|", 1)).encode() + SEP + ev5_curve().encode())
# a header count of 2e9 samples with a 20-sample curve: refused without allocating 16 GB first
put("record_ev5/count_2e9", b"E" + ev5_head(ev5_row(1, "XG", nlp=2 * 10**9)).encode() + SEP + ev5_curve().encode())
# ISO-MME Number of samples beyond size_t (undefined conversion) and 4e9 declared, 12 present
put("record_mme/huge_count", b"D" + SEP.join(s.encode() for s in (mme, chn, mme_chan().replace(":12\n", ":1e30\n"))))
put("record_mme/count_4e9", b"D" + SEP.join(s.encode() for s in (mme, chn, mme_chan().replace(":12\n", ":4000000000\n"))))

# ---- event records (firmware/logger.h layout, frames as firmware/evrec.h) ----
def crc16(c, data):
    for x in data:
        c ^= x << 8
        for _ in range(8):
            c = ((c << 1) ^ 0x1021) & 0xFFFF if c & 0x8000 else (c << 1) & 0xFFFF
    return c


def frame(kind, arg, payload, seq, index):
    tag = struct.pack("<H", kind << 12 | arg)
    c = crc16(crc16(crc16(crc16(0xFFFF, struct.pack("<I", seq)), payload), struct.pack("<H", index)), tag)
    return tag + payload + struct.pack("<H", 0 if c == 0xFFFF else c)


def event_record(pulse, fields=(), seq=1, sealed=True, version=4):
    """ID, WORDS frames of `fields` (u32 words from field 0 on), PULSE frames, SEAL."""
    out = [frame(1, version, struct.pack("<III", 0x56455343, version, seq), seq, 0)]
    words = list(fields)
    for k in range(0, len(words), 3):
        chunk = words[k:k + 3] + [0xFFFFFFFF] * (3 - len(words[k:k + 3]))
        out.append(frame(2, k, struct.pack("<III", *chunk), seq, len(out)))
    for k in range(0, len(pulse), 6):
        chunk = pulse[k:k + 6]
        out.append(frame(3, len(chunk), struct.pack("<%dh" % len(chunk), *chunk) + b"\xff" * (12 - 2 * len(chunk)), seq, len(out)))
    if sealed:
        out.append(frame(4, 0, struct.pack("<III", len(pulse), len(out), 0xFFFFFFFF ^ 0x56455343), seq, len(out)))
    return b"".join(out)


def f32(x):
    return struct.unpack("<I", struct.pack("<f", x))[0]

put("rec_decode/valid", event_record([int(-2000 * math.sin(math.pi * i / 60)) for i in range(60)],
                                     fields=[f32(10000), 1, f32(56.0), f32(0.0012), 10, 500, 540, 0, f32(0.0)] +
                                            [5000, 1200, 0, 0, 0, 0, 1, 1, f32(1.5), f32(0.01), f32(44.9)]))
put("rec_decode/nan_fields", event_record([32767, -32768, 0], fields=[f32(float("nan")), f32(float("inf")), f32(-0.0)]))
put("rec_decode/no_pulse", event_record([]))
put("rec_decode/cut", event_record([1, 2, 3, 4, 5, 6, 7], fields=[f32(10000)], sealed=False))
put("rec_decode/erased", b"\xff" * 4096)
put("rec_decode/bad_checksum", event_record([1, 2, 3])[:30] + b"\0\0" + event_record([1, 2, 3])[32:])
