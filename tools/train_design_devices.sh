#!/usr/bin/env bash
# Trains the recovery devices of the design suite (issue 9, experiment 4) other than the default one,
# one after another on the shipped walker and each sensor set's shipped predictor, with the same
# config and the same sample budget:
#   tools/train_design_devices.sh [EXOGUARD] [TOTAL_SAMPLES] [RANKS]
# Each run goes to trained/recovery-SENSORS-ACTUATION-training/ (stdout appended to its stdout.log);
# a run that has a checkpoint is resumed, one that has finished its budget is skipped, so the script
# can be killed and started again. Ship each with tools/ship_recovery_device.sh afterwards.
set -euo pipefail
exe=${1:-build/cli/exoguard}; budget=${2:-307200}; ranks=${3:-2}
designs=("imu sagittal" "encoder sagittal" "imu sagittal+frontal" "encoder sagittal+frontal"
         "imu+encoder sagittal+frontal")
mpi=(mpirun -np "$ranks")
# A Release Simbody outside the linker's path (tools/build_simbody_release.sh) reaches every rank.
[ -n "${LD_LIBRARY_PATH:-}" ] && mpi+=(-x LD_LIBRARY_PATH)
[ "$(id -u)" = 0 ] && export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
for d in "${designs[@]}"; do
    read -r sensors actuation <<< "$d"
    out=trained/recovery-$sensors-$actuation-training
    if [ -f "$out/metadata.json" ] && python3 -c "import json,sys; m=json.load(open(sys.argv[1])); \
sys.exit(0 if m['samples'] >= int(sys.argv[2]) else 1)" "$out/metadata.json" "$budget"; then
        echo "$out: done ($budget samples)"; continue
    fi
    resume=(); [ -f "$out/checkpoint.bin" ] && resume=(--resume)
    mkdir -p "$out"
    cmd=("$exe" train recovery --sensors "$sensors" --actuation "$actuation" --walk trained/walk
         --predictor "trained/predictor-$sensors" --config learning/configs/recovery.toml
         --total-samples "$budget" --out "$out" "${resume[@]}")
    echo "$(date -u +%FT%TZ) ${mpi[*]} ${cmd[*]}" | tee -a "$out/stdout.log"
    "${mpi[@]}" "${cmd[@]}" >> "$out/stdout.log" 2>&1
done
