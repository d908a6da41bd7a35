#!/bin/sh
# Acceptance of the strain-mode index beta from the period's joint first strain mode
# (issue 18), on simulated periods of 30 passages with irregularity on, the default
# traffic (72-83 m/s, CRH2 and CRH380A) and mixed loads, against a healthy baseline of
# two such periods per seed that 'calibrate' marks:
# - conditions V (4.3 m) and IX (4.3 m and 22.3 m) of the paper's Table 7 and VII
#   (16.3 m, the sensor picked here) at alpha 20 % and 30 %, ten seeds each: beta
#   reported for every finding in at least 9 of 10 seeds; alpha from beta within 7
#   points of the truth in at least 9 of 10 (each condition, degree and zone), its 95 %
#   interval holding the truth in at least 9 of 10 of all the cases;
# - healthy periods: no finding, and the beta of every sensor within its band of
#   zero change (|beta / sigma| within the 95 % Bonferroni bound over the sensors);
# - noise-free records: the joint shape against each passage's own shape, MAC > 0.999.
# The noise is 0.10 ue, not the default 0.5 ue: the Cramer-Rao bound (README, "The
# strain-mode index beta"; bench_beta_bound) puts alpha from beta at S05 within 7
# points in 9 of 10 seeds out of reach above about 0.14 ue with 30 passages a period.
# The default noise is run once too (condition V at 30 %): beta is then given with its
# sigma but not reported as alpha, and the basis says why.
# SW_QUICK=1 (the sanitizer build): one seed of condition V at 30 %, one healthy
# period, the noise-free check on 6 passages; the counts then ask for every seed.
BIN=$1
. "$(dirname "$0")/lib/harness.sh"
QUICK=${SW_QUICK:-0}
NP=30
NOISE=0.1
seeds="1 2 3 4 5 6 7 8 9 10"
conds="V IX VII"
alphas="20 30"
n_healthy=3
if [ "$QUICK" = 1 ]; then
  seeds="1"
  conds="V"
  alphas="30"
  n_healthy=1
fi
M="$T/manifest"
: > "$M"
# sim PERIOD SEED TRUTH NOISE BASELINE [simulate options]: TRUTH "x:alpha,..." or "-"
# (healthy) or "base"; BASELINE the period it is assessed against
sim() {
  sim_p=$1 sim_s=$2 sim_truth=$3 sim_noise=$4 sim_b=$5
  shift 5
  "$BIN" -q simulate -o "$T/rec/$sim_p" --period "$sim_p" --passages "$NP" --seed "$sim_s" --noise "$sim_noise" \
    --jobs 2 "$@" > /dev/null 2> "$T/sim.err" || bad "simulate $sim_p: $(cat "$T/sim.err")"
  echo "$sim_p $sim_truth $sim_noise $sim_b" >> "$M"
}
dmg() { echo "--damage span=2,x=$1,length=1,alpha=0.$2"; }
month() { echo "$(($1 + ($2 - 1) / 12))-$(printf %02d $((($2 - 1) % 12 + 1)))"; }

# every seed its own baseline (two months of 30 passages, calibrated), so the seeds
# are independent trials; its degraded periods are assessed against it
k=1
for s in $seeds; do
  b1=$(month 2024 $((2 * s - 1))) b2=$(month 2024 $((2 * s)))
  b="$b1..$b2"
  sim "$b1" $((500 + s)) base "$NOISE" -
  sim "$b2" $((600 + s)) part "$NOISE" -
  for c in $conds; do
    for a in $alphas; do
      case $c in
      V) sim "$(month 2027 $k)" $((1000 + k)) "4.3:$a" "$NOISE" "$b" $(dmg 4.3 "$a") ;;
      IX) sim "$(month 2027 $k)" $((1000 + k)) "4.3:$a,22.3:$a" "$NOISE" "$b" $(dmg 4.3 "$a") $(dmg 22.3 "$a") ;;
      VII) sim "$(month 2027 $k)" $((1000 + k)) "16.3:$a" "$NOISE" "$b" $(dmg 16.3 "$a") ;;
      esac
      k=$((k + 1))
    done
  done
done
i=1
for s in $seeds; do
  [ $i -gt $n_healthy ] && break
  sim "$(month 2035 $i)" $((2000 + i)) - "$NOISE" "$(month 2024 $((2 * s - 1)))..$(month 2024 $((2 * s)))"
  i=$((i + 1))
done
# the default noise, once, against a baseline of the default noise
if [ "$QUICK" != 1 ]; then
  sim 2036-01 3000 base 0.5 -
  sim 2036-02 3002 part 0.5 -
  sim 2036-03 3001 4.3:30 0.5 2036-01..2036-02 $(dmg 4.3 30)
fi

"$BIN" -q ingest -a "$T/a.db" --jobs 2 "$T/rec" > /dev/null 2> "$T/err" || bad "ingest: $(cat "$T/err")"
# each baseline (its first month says "base", the second "part") calibrated as a range
awk '$2 != "base" && $2 != "part" { print $4 }' "$M" | sort -u > "$T/baselines"
while read -r b; do
  "$BIN" -q calibrate -a "$T/a.db" --baseline "$b" --jobs 2 > "$T/cal.out" 2> "$T/err" ||
    bad "calibrate $b: $(cat "$T/err")"
done < "$T/baselines"
check '[ "$(wc -l < "$T/baselines")" -ge 1 ]' "the baselines calibrated: $(tr '\n' ' ' < "$T/baselines")"
while read -r p truth noise b; do
  [ "$truth" = base ] || [ "$truth" = part ] && continue
  "$BIN" -q assess -a "$T/a.db" --period "$p" --baseline "$b" -o "$T/$p.json" 2> "$T/err" ||
    bad "assess $p: $(cat "$T/err")"
done < "$M"

python3 - "$T" "$M" "$QUICK" > "$T/verdict" << 'PY'
import json, sys, collections
T, M, quick = sys.argv[1], sys.argv[2], sys.argv[3] == "1"
fails, notes = [], []
# per (zones, alpha): seeds with beta reported at every finding; per zone: within 7, covered
reported = collections.defaultdict(lambda: [0, 0])
within = collections.defaultdict(lambda: [0, 0])
covered = collections.defaultdict(lambda: [0, 0])
errors = []
for line in open(M):
    p, truth, noise, _ = line.split()
    if truth in ("base", "part"):
        continue
    s = json.load(open(f"{T}/{p}.json"))["spans"][0]
    sm = s["strain_mode"]
    if not sm["fitted"]:
        fails.append(f"{p}: no strain mode: {sm['why']}")
        continue
    if truth == "-":
        if s["damage"]:
            fails.append(f"{p} healthy: findings {[(d['sensor'], d['x_m']) for d in s['damage']]}")
        zs = [(e["sensor"], e["z"]) for e in sm["sensors"] if e["z"] is not None]
        worst = max(zs, key=lambda e: abs(e[1]))
        notes.append(f"{p} healthy: {len(zs)} sensors, largest |z| {abs(worst[1]):.2f} at {worst[0]}, band {sm['z_family']:.2f}")
        if sm["sensors_beyond"] != 0 or abs(worst[1]) > sm["z_family"]:
            fails.append(f"{p} healthy: beta beyond its zero-change band at {worst[0]} (z {worst[1]:.2f}, band {sm['z_family']:.2f})")
        continue
    zones = [(float(z.split(":")[0]), float(z.split(":")[1])) for z in truth.split(",")]
    key = (truth.split(":")[0] if len(zones) == 1 else "IX", zones[0][1], noise)
    all_reported = True
    for x, a in zones:
        near = [d for d in s["damage"] if abs(d["x_m"] - x) <= 1.0]
        if not near:
            fails.append(f"{p}: zone at {x} m not located")
            all_reported = False
            continue
        d = min(near, key=lambda d: abs(d["x_m"] - x))
        ab, ci = d["alpha_from_beta_pct"], d["alpha_from_beta_ci_pct"]
        zk = (key, x)
        within[zk][1] += 1
        covered[zk][1] += 1
        notes.append(f"{p} {noise} ue zone {x} alpha {a}: beta {d['beta_pct']:.1f} +- {d['beta_sigma_pct']:.1f}, "
                     f"alpha from beta {ab if ab is None else round(ab, 1)} {ci}, half-width {d['beta_alpha_halfwidth_pct']}, "
                     f"from strain {d['alpha_from_strain_pct']:.1f}, reported {d['beta_reported']}, disagree {d['alpha_disagree']}")
        if not d["beta_reported"]:
            all_reported = False
            if noise == "0.5" and "too uncertain" not in d["beta_basis"]:
                fails.append(f"{p}: at 0.5 ue beta unreported but the basis does not say why: {d['beta_basis']}")
            continue
        errors.append(ab - a)
        within[zk][0] += abs(ab - a) <= 7
        covered[zk][0] += ci[0] <= a <= ci[1]
    reported[key][1] += 1
    reported[key][0] += all_reported
need = lambda n: n if quick else (9 * n + 9) // 10  # 9 of 10
for k, (good, n) in sorted(reported.items()):
    if k[2] == "0.5":
        continue
    notes.append(f"{k}: beta reported at every finding in {good} of {n} seeds")
    if good < need(n):
        fails.append(f"{k}: beta reported at every finding in only {good} of {n} seeds")
pooled = [0, 0]
for k, (good, n) in sorted(within.items()):
    if k[0][2] == "0.5":
        continue
    notes.append(f"{k}: alpha from beta within 7 points in {good} of {n}, interval covering in {covered[k][0]} of {n}")
    if good < need(n):
        fails.append(f"{k}: alpha from beta within 7 points in only {good} of {n}")
    pooled[0] += covered[k][0]
    pooled[1] += n
# the coverage over all cases, as acceptance.sh counts it: a 95 % interval holds 9 of 10
# in each of the eight groups only 49 % of the time, in 9 of 10 of all 80 cases nearly always
notes.append(f"alpha from beta's interval covers the truth in {pooled[0]} of {pooled[1]}")
if pooled[0] < (pooled[1] if quick else 0.9 * pooled[1]):
    fails.append(f"alpha from beta's interval covers the truth in only {pooled[0]} of {pooled[1]}")
if errors:
    print(f"alpha from beta - truth: mean {sum(errors)/len(errors):+.2f}, max |.| {max(abs(e) for e in errors):.2f} over {len(errors)}")
for n in notes:
    print(n)
for f in fails:
    print("FAIL " + f)
PY
check '! grep -q "^FAIL" "$T/verdict"' "acceptance: $(grep "^FAIL" "$T/verdict" | head -8 | tr '\n' ';')"
cat "$T/verdict" >&2

# noise-free records: the joint shape against each passage's own (MAC > 0.999)
nq=12
[ "$QUICK" = 1 ] && nq=6
for qp in 2030-01 2030-02; do
  "$BIN" -q simulate -o "$T/q/$qp" --period $qp --passages $nq --seed "${qp#2030-0}" --noise 0 > /dev/null 2> "$T/err" ||
    bad "simulate noise-free: $(cat "$T/err")"
done
"$BIN" -q ingest -a "$T/q.db" "$T/q" > /dev/null 2> "$T/err"
"$BIN" -q assess -a "$T/q.db" --period 2030-02 --baseline 2030-01 -o "$T/q.json" 2> "$T/err" ||
  bad "assess noise-free: $(cat "$T/err")"
python3 - "$T/q.db" "$T/q.json" > "$T/mac" << 'PY'
import json, sqlite3, sys
db = sqlite3.connect(sys.argv[1])
sm = json.load(open(sys.argv[2]))["spans"][0]["strain_mode"]
joint = {e["sensor"]: e["phi"] for e in sm["sensors"]}
rows = db.execute("select p.id, f.sensor, f.mode_amp, p.free_snr_db from sensor_features f join passages p "
                  "on p.id = f.passage_id where f.mode_amp is not null and p.period = '2030-02' order by p.id, f.sensor").fetchall()
per = {}
for pid, sensor, amp, snr in rows:
    per.setdefault(pid, ({}, snr))[0][sensor] = amp
worst = 1.0
for pid, (shape, snr) in per.items():
    ids = [i for i in shape if i in joint and joint[i] is not None]
    a = [shape[i] for i in ids]
    b = [joint[i] for i in ids]
    mac = sum(x * y for x, y in zip(a, b)) ** 2 / (sum(x * x for x in a) * sum(y * y for y in b))
    worst = min(worst, mac)
    print(f"{pid}: free SNR {snr:.1f} dB, MAC {mac:.6f}")
print(f"passages {len(per)}, {sm['passages']} in the joint fit, worst MAC {worst:.6f}")
PY
check '[ $? -eq 0 ] && awk "/worst MAC/ { exit !(\$NF > 0.999) }" "$T/mac"' \
  "noise-free: every passage's shape against the joint one, MAC > 0.999 ($(tail -1 "$T/mac"))"
cat "$T/mac" >&2
finish
