#!/usr/bin/env bash
# Calibration in simulation, end to end: the plant is the true RAVEN II left arm, cable-driven (with
# a 50 g tool nobody modelled, elastic cables, 4000-count motor encoders, and on its rotors the
# Coulomb friction of 0.3 N m, 0.3 N m, 1.5 N at the joints with stiction 1.3 times it); the
# controller starts from a deliberately wrong model (masses +-20 %, centres of mass moved 15 mm)
# and estimates the links from the motors (--joint-estimate elastic). For 2 minutes of robot time
# the base steps through five tilts while the controller visits four poses chosen for excitation,
# holding each twice (approached from below, then from above); gravcomp-log holds extracts the
# holds (the controller's link estimate as their positions, their pair and side),
# gravcomp-identify identifies the masses and the static friction, and tilted holds at 0, 10, 20
# and 25 degrees about y are rerun with the wrong and the identified model: the PD term's share of
# the holding torque, before and after.
#
#   bash scripts/identify-demo.sh             # results in build/identify-demo/
#   PORT=7810 bash scripts/identify-demo.sh
set -euo pipefail
cd "$(dirname "$0")/.."
port=${PORT:-7710}
out=build/identify-demo
calibration_time=120
move_time=${MOVE_TIME:-3}    # s per visit moving: the carriage's 60 kg of reflected rotor must stop on its friction
check_time=${CHECK_TIME:-$(( 8 * move_time + 28 ))}  # two visits of each pose, moving, then 3.5 s still
tilts="tilt-steps roll=[0,15,-15,0,0] pitch=[0,0,0,15,-20] hold=22 move=2"

bash scripts/setup.sh >/dev/null
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build --parallel 2 --target gravcomp-hub gravcomp-plant gravcomp-controller gravcomp-log gravcomp-identify >/dev/null
mkdir -p "$out"
rm -f "$out"/*.lcmlog "$out"/*.txt

# The truth has a 50 g tool at the tool tip; the wrong model has every link off (fixed factors and
# shifts, so that the run is reproducible).
/usr/bin/python3 - urdf/raven_left.urdf "$out/truth.urdf" "$out/wrong.urdf" <<'PY'
import sys, xml.etree.ElementTree as ET
source, truth_path, wrong_path = sys.argv[1:]
truth = ET.parse(source)
tip = truth.getroot().find("link[@name='tool_tip']")
inertial = ET.SubElement(tip, "inertial")
ET.SubElement(inertial, "origin", xyz="0 0 0", rpy="0 0 0")
ET.SubElement(inertial, "mass", value="0.05")
ET.SubElement(inertial, "inertia", ixx="1e-6", ixy="0", ixz="0", iyy="1e-6", iyz="0", izz="1e-6")
truth.write(truth_path)
wrong = ET.parse(source)
factors = {"link1": 1.2, "link2": 0.8, "link3": 1.2}
shifts = {"link1": (0.015, -0.015, 0.015), "link2": (-0.015, 0.015, 0.015), "link3": (0.015, 0.015, -0.015)}
for name, factor in factors.items():
    i = wrong.getroot().find(f"link[@name='{name}']/inertial")
    mass = i.find("mass")
    mass.set("value", repr(float(mass.get("value")) * factor))
    origin = i.find("origin")
    xyz = [float(v) + d for v, d in zip(origin.get("xyz").split(), shifts[name])]
    origin.set("xyz", " ".join(repr(v) for v in xyz))
wrong.write(wrong_path)
PY

pids=()
cleanup() { for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done; }
trap cleanup EXIT
hub=$(GRAVCOMP_HUB_LOG="$out/hub.log" bash scripts/start-hub.sh "$port")
pids+=("$hub")
url="tcpq://127.0.0.1:$port"
# Per motor at the rotor: the joints' 0.3 N m, 0.3 N m, 1.5 N through each motor's ratio (136.2,
# 121.5 rad/rad, 2158.6 rad/m), sticking at 1.3 times that.
coulomb=0.0022026432,0.0024691358,0.00069489484
stiction=0.0028634361,0.0032098765,0.00090336329
plant_common=(--lcm-url "$url" --lockstep --urdf "$out/truth.urdf" --cable-model elastic --rotor-coulomb "$coulomb"
              --stiction "$stiction" --encoder-counts 4000 --wait-limit 30)

# One run: $1 tag, $2 controller URDF, $3 base motion, $4 seconds, $5 seconds still per hold.
run() {
  local tag=$1 model=$2 motion=$3 seconds=$4 hold=$5
  lcm-logger --lcm-url="$url" -f "$out/$tag.lcmlog" >/dev/null 2>&1 &
  local logger=$!
  pids+=("$logger")
  build/bin/gravcomp-controller --lcm-url "$url" --urdf "$model" --mode pd+dg --joint-estimate elastic --target identify --poses 4 \
    --move-time "$move_time" --hold-time "$hold" \
    >"$out/controller_$tag.txt" 2>&1 &
  local controller=$!
  pids+=("$controller")
  sleep 0.5
  build/bin/gravcomp-plant "${plant_common[@]}" --motion "$motion" --duration "$seconds" >"$out/plant_$tag.txt" 2>&1
  kill -INT "$controller"; wait "$controller" || true
  sleep 0.3
  kill -INT "$logger"; wait "$logger" || true
}

echo "identify-demo: calibration, $calibration_time s of robot time: base '$tilts', four poses held in turn"
start=$(date +%s)
run calibration "$out/wrong.urdf" "$tilts" "$calibration_time" 2
build/bin/gravcomp-log holds "$out/calibration.lcmlog" --positions estimate >"$out/holds.csv" 2>"$out/holds.txt" ||
  { cat "$out/holds.txt"; exit 1; }
echo "  $(tail -n1 "$out/holds.txt" | sed 's/^gravcomp-log: //')"
build/bin/gravcomp-identify --urdf "$out/wrong.urdf" --holds "$out/holds.csv" --out-urdf "$out/identified.urdf" \
  --report "$out/report.md" --friction >"$out/identify.txt"
head -n 2 "$out/identify.txt" | sed 's/^/  /'
grep '^friction' "$out/identify.txt" | sed 's/^/  /'
/usr/bin/python3 - "$coulomb" "$stiction" "$(grep '^friction:' "$out/identify.txt" | cut -d' ' -f2)" <<'PY'
import sys
# The plant's friction in joint space: each rotor's through T^T (every motor turns the same way as
# its joint when the pose is approached from one side). A rotor that slides to a stop sticks
# holding its sliding friction; its static level above that is only ever reached by a push from
# standing, which a hold does not make. So the holds show the sliding level.
t = [[136.2, 0, 0], [121.5 * 0.14545, 121.5, 0], [2158.6 * 0.0077973826, 2158.6 * 0.008077387, 2158.6]]
def joint_space(arg):
    s = [float(v) for v in arg.split(",")]
    return [sum(abs(t[k][j]) * s[k] for k in range(3)) for j in range(3)]
sliding, static = joint_space(sys.argv[1]), joint_space(sys.argv[2])
found = [float(v) for v in sys.argv[3].split(",")]
def off(levels): return ", ".join("%+.0f %%" % (100 * (f - e) / e) for f, e in zip(found, levels))
print("  the plant's friction (joint space): sliding " + ", ".join("%.4g" % e for e in sliding) + "; static " +
      ", ".join("%.4g" % e for e in static))
print("  identified against the sliding level: " + off(sliding) + " (goal: within 20 %); against the static level: " + off(static))
PY

echo
echo "Tilted holds about y, PD+DG with the wrong and with the identified model: the PD term's share of the"
echo "RMS holding torque at steady state (the same four poses, each approached from both sides, $check_time s per run)"
for deg in 0 10 20 25; do
  for model in wrong identified; do
    run "check_${model}_$deg" "$out/$model.urdf" "tilt axis=y deg=$deg" "$check_time" 3.5
  done
done
/usr/bin/python3 - "$out" <<'PY'
import math, subprocess, sys, csv, os
out = sys.argv[1]
def share(tag):
    d = f"{out}/csv_{tag}"
    subprocess.run(["build/bin/gravcomp-log", "csv", f"{out}/{tag}.lcmlog", d], check=True, stdout=subprocess.DEVNULL)
    rows = list(csv.DictReader(open(f"{d}/GRAVCOMP_STATUS.csv")))
    n = int(rows[0]["num_joints"])
    # Holding at steady state: the target has not moved for 2.5 s. Each hold's mean PD and total
    # torque; a stuck rotor leaves the PD term anywhere within its stiction, the opposite way on the
    # pose's other side, so the two holds of a pair (one pose, both sides) are averaged first: what
    # is left of PD is what the gravity term got wrong.
    holds = {}; still_since = None; last = None
    for r in rows:
        # the robot's clock (the state's stamp): in lockstep it runs faster or slower than the log's
        target = tuple(float(r[f"target_{i}"]) for i in range(n)); t = 1e-6 * float(r["state_utime"])
        if target != last: still_since = t; last = target
        pair, side = int(r["hold_pair"]), int(r["hold_side"])
        if t - still_since < 2.5 or pair < 0: continue
        h = holds.setdefault((pair, side), [[0.0] * n, [0.0] * n, 0])
        for i in range(n):
            h[0][i] += float(r[f"pd_{i}"]); h[1][i] += float(r[f"total_{i}"])
        h[2] += 1
    pairs = [p for p, s in holds if s == -1 and (p, 1) in holds]
    def mean(key, k, i): return holds[key][k][i] / holds[key][2]
    raw = [math.sqrt(sum(mean(h, 0, i) ** 2 for h in holds) / max(sum(mean(h, 1, i) ** 2 for h in holds), 1e-300)) for i in range(n)]
    paired = [math.sqrt(sum((0.5 * (mean((p, -1), 0, i) + mean((p, 1), 0, i))) ** 2 for p in pairs) /
                        max(sum((0.5 * (mean((p, -1), 1, i) + mean((p, 1), 1, i))) ** 2 for p in pairs), 1e-300)) for i in range(n)]
    return raw, paired, len(pairs)
print("| tilt | model      | PD share J1 |     J2 |     J3 | over pairs J1 |     J2 |     J3 | pairs |")
print("|---|---|---|---|---|---|---|---|---|")
worst_after = 0.0
for deg in [0, 10, 20, 25]:
    for model in ["wrong", "identified"]:
        raw, paired, count = share(f"check_{model}_{deg}")
        if model == "identified": worst_after = max(worst_after, max(paired))
        print(f"| {deg:3d}° | {model:10} | {100*raw[0]:10.2f}% | {100*raw[1]:5.2f}% | {100*raw[2]:5.2f}% | "
              f"{100*paired[0]:12.2f}% | {100*paired[1]:5.2f}% | {100*paired[2]:5.2f}% | {count:5d} |")
print(f"\nlargest PD share after identification, each pair of holds averaged (stiction cancelled): {100*worst_after:.2f}% "
      "(goal: at most 2 %)")
PY
echo
echo "holds: $out/holds.csv   identified model: $out/identified.urdf   report: $out/report.md"
echo "wall time: $(( $(date +%s) - start )) s"
