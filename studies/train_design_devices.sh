#!/usr/bin/env bash
# Trains the recovery devices of the design suite (issue 9, experiment 4) other than the default one,
# one after another on the shipped walker and each sensor set's shipped predictor, with the same
# config and the same sample budget:
#   studies/train_design_devices.sh [EXOGUARD] [TOTAL_SAMPLES] [RANKS] [CONFIG] [WALK] [PREDICTOR_PREFIX] [OUT_SUFFIX]
# CONFIG defaults to configs/recovery.toml, WALK to trained/walk, PREDICTOR_PREFIX to
# trained/predictor- (each set's predictor is PREFIX + SENSORS + the part of the prefix after "%",
# so trained/walk-finetune-exo-hip025-training/predictor-%-5700 names predictor-imu-5700 and so on)
# and OUT_SUFFIX to -training.
# Each run goes to trained/recovery-SENSORS-ACTUATION-OUT_SUFFIX (stdout appended to its stdout.log);
# a run that has a checkpoint is resumed, one that has finished its budget is skipped, so the script
# can be killed and started again. Ship each with `exoguard device ship` afterwards.
set -euo pipefail
exe=${1:-build/cli/exoguard}; budget=${2:-307200}; ranks=${3:-2}
config=${4:-configs/recovery.toml}; walk=${5:-trained/walk}; predictor_prefix=${6:-trained/predictor-}
out_suffix=${7:--training}
[ -f "$config" ] || { echo "train_design_devices: CONFIG $config: no such file" >&2; exit 2; }
[ -f "$walk/policy.exgp" ] || { echo "train_design_devices: WALK $walk: no policy.exgp" >&2; exit 2; }
designs=("imu sagittal" "encoder sagittal" "imu sagittal+frontal" "encoder sagittal+frontal"
         "imu+encoder sagittal+frontal")
mpi=(mpirun -np "$ranks")
# A Release Simbody outside the linker's path (tools/build_simbody_release.sh) reaches every rank.
[ -n "${LD_LIBRARY_PATH:-}" ] && mpi+=(-x LD_LIBRARY_PATH)
[ "$(id -u)" = 0 ] && export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
for d in "${designs[@]}"; do
    read -r sensors actuation <<< "$d"
    out=trained/recovery-$sensors-$actuation$out_suffix
    predictor=${predictor_prefix%%\%*}$sensors
    [[ $predictor_prefix == *%* ]] && predictor+=${predictor_prefix#*%}
    [ -f "$predictor/metadata.json" ] || { echo "train_design_devices: predictor $predictor: no metadata.json" >&2; exit 2; }
    if [ -f "$out/metadata.json" ] && python3 -c "import json,sys; m=json.load(open(sys.argv[1])); \
sys.exit(0 if m['samples'] >= int(sys.argv[2]) else 1)" "$out/metadata.json" "$budget"; then
        echo "$out: done ($budget samples)"; continue
    fi
    resume=(); [ -f "$out/checkpoint.bin" ] && resume=(--resume)
    mkdir -p "$out"
    cmd=("$exe" train recovery --sensors "$sensors" --actuation "$actuation" --walk "$walk"
         --predictor "$predictor" --config "$config"
         --total-samples "$budget" --out "$out" "${resume[@]}")
    echo "$(date -u +%FT%TZ) ${mpi[*]} ${cmd[*]}" | tee -a "$out/stdout.log"
    "${mpi[@]}" "${cmd[@]}" >> "$out/stdout.log" 2>&1
done
