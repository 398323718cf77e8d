#!/usr/bin/env bash
# Builds gravcomp-eval and prints the compensation torques of both RAVEN II arms at home
# on a base tilted 0..25 degrees about each horizontal axis, next to the static-gravity (SG)
# torques a controller that assumes a level base would apply.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh >/dev/null
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build --parallel 2 --target gravcomp-eval >/dev/null
eval_bin=build/bin/gravcomp-eval
home="0.52359877559829882,1.5707963267948966,0.40"   # J: 30 deg, 90 deg, 0.40 m

tau_of() {  # prints the three numbers of "tau"
  "$eval_bin" "$@" | sed -e 's/.*"tau": \[\([^]]*\)\].*/\1/' -e 's/,//g'
}

echo "RAVEN II at home (J = 30 deg, 90 deg, 0.40 m); base tilted by the angle about the axis."
echo "DG = the torques that hold the arm (from the accelerometer); SG = what a level-base model applies."
printf "%-5s %-4s %5s | %10s %10s %10s | %10s %10s %10s\n" arm axis deg "DG J1 N*m" "DG J2 N*m" "DG J3 N" \
  "SG err J1" "SG err J2" "SG err J3"
for arm in left right; do
  read -r s1 s2 s3 < <(tau_of --model "raven-$arm" --q "$home" --gravity 0,0,-9.81)
  for axis in x y; do
    for deg in 0 5 10 15 20 25; do
      # The accelerometer, aligned with the tilted base, reads +9.81 along the world's up.
      accel=$(awk -v d="$deg" -v a="$axis" 'BEGIN { t = d * atan2(0, -1) / 180; g = 9.81;
        if (a == "x") printf "0,%.17g,%.17g", g * sin(t), g * cos(t);
        else printf "%.17g,0,%.17g", -g * sin(t), g * cos(t) }')
      read -r t1 t2 t3 < <(tau_of --model "raven-$arm" --q "$home" --accel "$accel")
      printf "%-5s %-4s %5d | %10.4f %10.4f %10.4f | %10.4f %10.4f %10.4f\n" "$arm" "$axis" "$deg" \
        "$t1" "$t2" "$t3" "$(awk -v a="$s1" -v b="$t1" 'BEGIN{print a-b}')" \
        "$(awk -v a="$s2" -v b="$t2" 'BEGIN{print a-b}')" "$(awk -v a="$s3" -v b="$t3" 'BEGIN{print a-b}')"
    done
  done
done
