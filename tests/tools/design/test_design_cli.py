"""`wimu design` against the theory of the whitening filter, computed here independently:
W(s) = (1 + s tau)/(1 + s tau k), k = sqrt(qu/(qc+qu)), qc = 2 tau sigma_c^2, qu = sigma_u^2 Ts,
bilinear at fs: zero z = (2 fs tau - 1)/(2 fs tau + 1), pole z = (2 fs tau k - 1)/(2 fs tau k + 1);
the gain at the unity frequency is 1 and at DC it is k (unity at Nyquist) or 1 (--dc).
Usage: test_design_cli.py WIMU WORKDIR"""
import cmath
import json
import math
import os
import subprocess
import sys

wimu, work = sys.argv[1], sys.argv[2]
os.makedirs(work, exist_ok=True)
failures = []


def check(cond, msg):
    if not cond:
        failures.append(msg)
        print("FAIL:", msg)


def gain(c, f, fs):
    z = cmath.exp(-2j * math.pi * f / fs)  # z^-1
    return abs((c["b0"] + c["b1"] * z) / (1 + c["a1"] * z))


# The paper's point through its bilinear map: a = -0.86, b = -0.52, Ho = 0.28 m, Ts = 0.1 s.
a, b, ho, ts = -0.86, -0.52, 0.28, 0.1
tau = ts / 2 * (1 - a) / (1 + a)
su = ho * (1 - b) / (1 - a)
sc = 2 * ho * math.sqrt((b - a) * (1 - a * b) / ((1 + a) * (1 - a) ** 3))
model = os.path.join(work, "model.json")
json.dump({"tau_s": tau, "sigma_c_m": sc, "sigma_u_m": su, "s_m": math.hypot(sc, su), "a": a, "b": b, "ho": ho,
           "ts_s": ts, "windows": 1}, open(model, "w"))
qc, qu = 2 * tau * sc * sc, su * su * ts
k = math.sqrt(qu / (qc + qu))

for fs, unity, dc in ((50.0, 25.0, False), (50.0, 10.0, False), (100.0, 50.0, False), (50.0, 0.0, True)):
    out = os.path.join(work, f"filter-{fs}-{unity}-{dc}.json")
    args = [wimu, "design", model, "--fs", str(fs), "--out", out] + (["--dc"] if dc else ["--unity-hz", str(unity)])
    r = subprocess.run(args, capture_output=True, text=True)
    check(r.returncode == 0, f"design {args}: {r.stderr}")
    if r.returncode:
        continue
    f = json.load(open(out))
    for key in ("b0", "b1", "a1"):
        check(isinstance(f.get(key), float), f"filter key {key}")
    check(abs(gain(f, 0.0 if dc else unity, fs) - 1.0) < 1e-9, f"unity gain at {unity} Hz (fs {fs})")
    check(abs(-f["b1"] / f["b0"] - (2 * fs * tau - 1) / (2 * fs * tau + 1)) < 1e-9, "digital zero")
    check(abs(-f["a1"] - (2 * fs * tau * k - 1) / (2 * fs * tau * k + 1)) < 1e-9, "digital pole")
    check(abs(f["zero_hz"] - 1 / (2 * math.pi * tau)) < 1e-9 and abs(f["pole_hz"] - 1 / (2 * math.pi * tau * k)) < 1e-9,
          "pole and zero frequencies")
    if dc:
        check(abs(f["dc_gain"] - 1.0) < 1e-9, "DC gain 1 with --dc")
    elif unity == fs / 2:
        check(abs(f["dc_gain"] - k) < 1e-9, f"DC gain k = {k} with unity at Nyquist")
    if f.get("q29_usable"):
        for key in ("b0", "b1", "a1"):
            check(f[key + "_q29"] == round(f[key] * 2 ** 29), f"{key}_q29 is round({key} * 2^29)")
    elif not dc:
        check(False, f"Q2.29 form expected for unity at {unity} Hz")

# The paper's numbers: pole near 1 Hz, zero two octaves lower, DC gain about 0.21.
f = json.load(open(os.path.join(work, "filter-50.0-25.0-False.json")))
check(0.8 < f["pole_hz"] < 1.2 and 1.7 < math.log2(f["pole_hz"] / f["zero_hz"]) < 2.3, "pole ~1 Hz, zero 2 octaves down")
check(0.19 < f["dc_gain"] < 0.25, f"DC gain about 0.21: {f['dc_gain']}")

# Bad model files.
for name, content, expect in (("nokey.json", "{\"tau_s\": 1}", "sigma_c_m"), ("notjson.json", "tau", "not JSON"),
                              ("neg.json", json.dumps({"tau_s": -1, "sigma_c_m": 0.2, "sigma_u_m": 0.2, "ts_s": 0.1}), "neg.json")):
    p = os.path.join(work, name)
    open(p, "w").write(content)
    r = subprocess.run([wimu, "design", p], capture_output=True, text=True)
    check(r.returncode != 0 and expect in r.stderr and name in r.stderr, f"{name}: {r.stderr.strip()}")

print("FAILED" if failures else "PASSED", len(failures))
sys.exit(1 if failures else 0)
