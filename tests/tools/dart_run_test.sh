#!/usr/bin/env bash
# Every variant's QD loop on the DART backend: `ruda run --engine dart` finishes, config.json and
# summary.json name the engine, and one seed gives the same archive on 1 and 2 threads. With
# rendering built (RENDER = ON): `ruda render` replays a DART run's elites on DART, bit for bit,
# and `ruda compare --video 2` writes two side-by-side clips; a DART folder written before DART's
# floor was a key replays on the plane it ran on. `--collision` and `--floor` are recorded, and
# refused without --engine dart. dart_run_test.sh RUDA [RENDER]
set -euo pipefail
ruda=$1
render=${2:-OFF}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo '{"batch_size": 8, "target_size": 30, "task_period": 2, "encoder_max_epochs": 2}' \
  > "$work/small.json"
for task_variant in forward:ruda forward:aurora halfroll:rmes halfroll:mes navigation:hc; do
  task=${task_variant%%:*} variant=${task_variant##*:}
  out="$work/$task-$variant"
  "$ruda" run --engine dart --task "$task" --variant "$variant" --seed 5 --iterations 3 \
    --threads 2 --config "$work/small.json" --out "$out" > "$out.log" 2>&1 ||
    { cat "$out.log"; exit 1; }
  for f in config.json summary.json; do
    grep -q '"engine": "dart"' "$out/$f" || { echo "$out/$f does not say engine dart"; exit 1; }
  done
  grep -q '"invalid_evaluations": 0' "$out/summary.json" ||
    { echo "$task/$variant: invalid evaluations on DART"; grep invalid "$out/summary.json"; exit 1; }
done
# thread count never changes results, on DART as on MuJoCo
"$ruda" run --engine dart --task forward --variant ruda --seed 5 --iterations 3 --threads 1 \
  --config "$work/small.json" --out "$work/one-thread" > /dev/null 2>&1
for f in genomes.npy descriptors.npy final_pose.npy archive.csv; do
  cmp "$work/forward-ruda/archive/$f" "$work/one-thread/archive/$f"
done
# --collision and --floor choose DART's world and are recorded; they are DART's alone
"$ruda" run --engine dart --collision ode --floor plane --task forward --variant mes --seed 5 \
  --iterations 1 --threads 2 --config "$work/small.json" --out "$work/ode-plane" > /dev/null 2>&1
grep -q '"dart_collision": "ode"' "$work/ode-plane/config.json" &&
  grep -q '"dart_floor": "plane"' "$work/ode-plane/config.json" ||
  { echo "--collision ode --floor plane not recorded"; cat "$work/ode-plane/config.json"; exit 1; }
if "$ruda" run --floor plane --iterations 1 --out "$work/mujoco-floor" > "$work/floor.log" 2>&1; then
  echo "--floor accepted on MuJoCo"; exit 1
fi
grep -q "ruda: error: --floor is DART's: give --engine dart" "$work/floor.log" || { cat "$work/floor.log"; exit 1; }
[ ! -e "$work/mujoco-floor" ] || { echo "a refused run left a folder"; exit 1; }
# and DART is not MuJoCo: the same seed's first evaluations end elsewhere
"$ruda" run --task forward --variant ruda --seed 5 --iterations 3 --threads 2 \
  --config "$work/small.json" --out "$work/mujoco" > /dev/null 2>&1
if cmp -s "$work/forward-ruda/archive/final_pose.npy" "$work/mujoco/archive/final_pose.npy"; then
  echo "the DART run's final poses equal MuJoCo's: the engine was not used"
  exit 1
fi
if [ "$render" = ON ] || [ "$render" = TRUE ] || [ "$render" = 1 ]; then
  # the stored final poses are DART's: replayed on DART they match, on MuJoCo they do not
  "$ruda" render --run "$work/forward-ruda" --select top:2 --seconds 0.5 --fps 10 --width 320 \
    --height 240 --out "$work/videos" > "$work/render.log" 2>&1 || { cat "$work/render.log"; exit 1; }
  [ "$(ls "$work/videos"/elite-*.mp4 | wc -l)" -eq 2 ] || { echo "not two videos"; exit 1; }
  cp -r "$work/forward-ruda" "$work/as-mujoco"
  sed -i 's/"engine": "dart"/"engine": "mujoco"/' "$work/as-mujoco/config.json"
  if "$ruda" render --run "$work/as-mujoco" --select top:1 --seconds 0.5 --out "$work/wrong" \
      > "$work/wrong.log" 2>&1; then
    echo "a DART run's elite replayed on MuJoCo matched its stored pose"; exit 1
  fi
  grep -q "the replay on mujoco does not reproduce the stored result" "$work/wrong.log" ||
    { cat "$work/wrong.log"; exit 1; }
  # a DART run folder written before "dart_floor" ran on the plane: it replays there, and the
  # same folder read as the lab's box floor does not
  "$ruda" run --engine dart --floor plane --task forward --variant mes --seed 5 --iterations 2 \
    --threads 2 --config "$work/small.json" --out "$work/plane" > /dev/null 2>&1
  cp -r "$work/plane" "$work/earlier"
  sed -i '/"dart_floor"/d' "$work/earlier/config.json"
  "$ruda" render --run "$work/earlier" --select top:1 --seconds 0.5 --fps 10 --width 320 \
    --height 240 --out "$work/earlier-videos" > "$work/earlier.log" 2>&1 ||
    { echo "an earlier DART run did not replay on its plane"; cat "$work/earlier.log"; exit 1; }
  cp -r "$work/plane" "$work/on-box"
  sed -i 's/"dart_floor": "plane"/"dart_floor": "box"/' "$work/on-box/config.json"
  if "$ruda" render --run "$work/on-box" --select top:1 --seconds 0.5 --out "$work/on-box-videos" \
      > "$work/on-box.log" 2>&1; then
    echo "a run made on the plane replayed on the box floor matched its stored pose"; exit 1
  fi
  grep -q "does not reproduce the stored result" "$work/on-box.log" || { cat "$work/on-box.log"; exit 1; }
  # MuJoCo left, DART right, one clip per controller
  "$ruda" compare --random 3 --video 2 --threads 2 --out "$work/compare" > "$work/compare.log" 2>&1 ||
    { cat "$work/compare.log"; exit 1; }
  for k in 0 1; do
    clip="$work/compare/videos/side-by-side-$k.mp4"
    size=$(ffprobe -v error -select_streams v:0 -show_entries stream=width,height,nb_frames \
           -of csv=p=0 "$clip")
    [ "$size" = "960,360,90" ] || { echo "$clip: $size, expected 960x360, 90 frames"; exit 1; }
  done
  [ ! -e "$work/compare/videos/side-by-side-2.mp4" ] || { echo "a third clip"; exit 1; }
fi
echo "every variant ran on DART; 1 and 2 threads identical; differs from MuJoCo"
