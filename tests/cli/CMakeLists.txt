# The program: bad input exits 2 and writes nothing; the main commands run.
set(EXO $<TARGET_FILE:exoguard>)
add_test(NAME cli_bad_input_exits_2
  COMMAND sh -c "rm -rf cli_bad_out; \"$0\" simulate --push magnitude=800,direction=0,start=0.5,duration=-1 --out cli_bad_out 2>err.txt; rc=$?; grep -q 'duration = -1 s' err.txt && test $rc -eq 2 && test ! -e cli_bad_out && \"$0\" simulate --no-such-flag; test $? -eq 2 && \"$0\" model --exo elbow; test $? -eq 2" ${EXO})
add_test(NAME cli_model_json COMMAND sh -c "\"$0\" model --exo sagittal --json | grep -q '\"constraint_equations\": 2'" ${EXO})
add_test(NAME cli_simulate_writes_motion
  COMMAND sh -c "rm -rf cli_sim_out; \"$0\" simulate --duration 0.5 --out cli_sim_out --json > sim.json && grep -q endheader cli_sim_out/motion.mot && head -1 cli_sim_out/trajectory.csv | grep -q hip_flexion_l_rad && grep -q '\"fell\"' sim.json" ${EXO})
# simulate --out's gait_trial.csv is a motion validate --motion reads: its push is found and the step after it judged.
add_test(NAME cli_simulate_motion_validates
  COMMAND sh -c "rm -rf cli_simv_out cli_simv_report; \"$0\" simulate --duration 4 --push magnitude=100,direction=0,start=2,duration=0.05 --out cli_simv_out > /dev/null || exit 1; grep -q '^# body_mass = ' cli_simv_out/gait_trial.csv || exit 1; \"$0\" validate --motion cli_simv_out/gait_trial.csv --suite foot_placement --no-figures --out cli_simv_report > v.txt 2>&1; rc=$?; if test $rc -gt 1; then cat v.txt; exit 1; fi; grep -q 'foot_placement.wang_max_error' v.txt || { cat v.txt; exit 1; }; grep -A1 '\"foot_placement.pushes\"' cli_simv_report/metrics.json | grep -q '\"value\": 1.0' || { grep -A1 '\"foot_placement.pushes\"' cli_simv_report/metrics.json; exit 1; }" ${EXO})
# The person: model --json lists the profile's strength, time constants and delay; a profile that
# does not exist is bad input; a walker trained before the profiles runs on paper unless told.
add_test(NAME cli_human_profile
  COMMAND sh -c "\"$0\" model --json --human-profile older > older.json || exit 1; grep -q '\"age_group\": \"over65\"' older.json && grep -q '\"reflex_delay_applied_s\": 0.04' older.json && grep -q 'Anderson et al. 2007 Table 3, knee,extension male over65' older.json || { head -c 3000 older.json; exit 1; }; \"$0\" model --json | grep -q '\"profile\": \"young\"' || exit 1; \"$0\" model --human-profile elderly 2>e.txt; test $? -eq 2 || exit 1; \"$0\" simulate --duration 0.1 --json > p.json && grep -q '\"human_profile\": \"paper\"' p.json || { cat p.json; exit 1; }; \"$0\" simulate --duration 0.1 --json --human-profile young | grep -q '\"human_profile\": \"young\"'" ${EXO})
# Pushes by velocity change: the force is dv x mass / duration, the survival curve comes in 0.1 m/s
# bins; one bound alone, or dv with --push-max, is bad input.
add_test(NAME cli_evaluate_pushes_by_dv
  COMMAND sh -c "\"$0\" evaluate walk --pushes 3 --push-dv-min 0.2 --push-dv-max 0.3 --after 1 --json > dv.json || exit 1; python3 -c \"import json; j=json.load(open('dv.json')); d=j['push_distribution']; m=d['pushed_mass_kg']; assert abs(d['max_N'] - 0.3*m/d['duration_s']) < 1e-6, d; c=j['survival_curve_by_dv']; assert sum(x['pushes'] for x in c) == 3 and all(x['dv_mps'] in ('0.2-0.3', '0.3-0.4') for x in c), c\" || exit 1; \"$0\" evaluate walk --pushes 3 --push-dv-min 0.2 2>/dev/null; test $? -eq 2 || exit 1; \"$0\" evaluate walk --pushes 3 --push-dv-min 0.2 --push-dv-max 0.3 --push-max 500 2>/dev/null; test $? -eq 2" ${EXO})
# The data-driven Floquet estimate on the shipped walker: 20 strides nudged by small pushes fit a
# 12-state Poincare map whose largest multiplier is inside the unit circle.
add_test(NAME cli_analyze_floquet_fit
  COMMAND sh -c "\"$0\" analyze floquet --policy \"$1\" --method fit --strides 20 --json > ff.json || { cat ff.json; exit 1; }; python3 -c \"import json; j=json.load(open('ff.json')); assert j['periodic_orbit_found'] and j['pairs'] == 20 and len(j['state']) == 12 and 0 < j['max_floquet_multiplier'] < 1, j\"" ${EXO} ${PROJECT_SOURCE_DIR}/trained/walk)
set_tests_properties(cli_analyze_floquet_fit PROPERTIES LABELS unit)
# stability --out: the region's files arrive together from a temporary folder beside --out, which
# is gone after; a file already in --out stays; the figure's script names its outputs relatively.
add_test(NAME cli_stability_out_whole
  COMMAND sh -c "rm -rf so .so.*; mkdir so; touch so/keep; \"$0\" stability --directions 3 --resolution 200 --out so > /dev/null || exit 1; for f in keep region.csv region.json; do test -e so/$f || { echo missing $f; exit 1; }; done; if ls -d .so.* 2>/dev/null; then echo 'temporary folder left'; exit 1; fi; if test -e so/stability_region.gp && grep -q \"set output '/\" so/stability_region.gp; then echo 'absolute output path'; exit 1; fi" ${EXO})
set_tests_properties(cli_stability_out_whole PROPERTIES LABELS unit)
set_tests_properties(cli_bad_input_exits_2 cli_model_json cli_simulate_writes_motion cli_simulate_motion_validates cli_human_profile cli_evaluate_pushes_by_dv PROPERTIES LABELS unit)
add_test(NAME cli_evaluate_missing_policy_exits_2
  COMMAND sh -c "\"$0\" evaluate walk --policy /nonexistent/policy --pushes 3 2>err2.txt; rc=$?; grep -q '/nonexistent/policy' err2.txt && test $rc -eq 2" ${EXO})
set_tests_properties(cli_evaluate_missing_policy_exits_2 PROPERTIES LABELS unit)
# Training under mpirun with 2 ranks: a link order that lets a stub MPI_Init (Debian's ipopt.pc
# brings the sequential MUMPS in) shadow Open MPI's aborts here before the first iteration.
add_test(NAME cli_train_walk_2ranks
  COMMAND sh -c "rm -rf cli_train_out; \"$0\" --allow-run-as-root --oversubscribe -n 2 \"$1\" train walk --config \"$2\" --out cli_train_out > train.txt 2>&1 || { cat train.txt; exit 1; }; test -s cli_train_out/policy.exgp && grep -q '\"ranks\": 2' cli_train_out/metadata.json && test $(wc -l < cli_train_out/curriculum.csv) -eq 5 && tail -1 cli_train_out/curriculum.csv | grep -q '^4,0,'"
  ${MPIEXEC_EXECUTABLE} ${EXO} ${CMAKE_CURRENT_SOURCE_DIR}/data/walk_tiny.toml)
set_tests_properties(cli_train_walk_2ranks PROPERTIES LABELS integration TIMEOUT 300)
# Resuming a 1-rank run on 2 ranks is bad input: exit 2, an error that names the checkpoint's field.
add_test(NAME cli_train_walk_resume_on_other_ranks_exits_2
  COMMAND sh -c "rm -rf cli_resume_out; \"$1\" train walk --config \"$2\" --out cli_resume_out > r1.txt 2>&1 || { cat r1.txt; exit 1; }; test -s cli_resume_out/checkpoint.bin || exit 1; \"$0\" --allow-run-as-root --oversubscribe -n 2 \"$1\" train walk --config \"$2\" --resume --out cli_resume_out > r2.txt 2>&1; rc=$?; if test $rc -ne 2; then cat r2.txt; echo \"exit $rc, expected 2\"; exit 1; fi; grep -q \"exoguard: error: checkpoint.*field 'rank_count'\" r2.txt || { cat r2.txt; exit 1; }"
  ${MPIEXEC_EXECUTABLE} ${EXO} ${CMAKE_CURRENT_SOURCE_DIR}/data/walk_tiny.toml)
set_tests_properties(cli_train_walk_resume_on_other_ranks_exits_2 PROPERTIES LABELS unit TIMEOUT 300)
if(EXOGUARD_SANITIZE)
  # Stopped right after MPI_Init, Open MPI's libevent thread leaves 32 bytes behind. Its stack has no
  # frame pointers: only the slow unwinder reaches libevent for tools/lsan_suppressions.txt.
  set_tests_properties(cli_train_walk_resume_on_other_ranks_exits_2 PROPERTIES
    ENVIRONMENT_MODIFICATION "ASAN_OPTIONS=string_append::fast_unwind_on_malloc=0")
endif()
# Kill-and-resume is bit-identical: walk and recovery training killed with SIGKILL at 5 random
# iterations each (after the first checkpoint) and resumed end with the unbroken run's policy, log
# and curriculum; the walker also on 2 ranks.
set(KILL_RESUME ${CMAKE_CURRENT_SOURCE_DIR}/kill_resume.sh)
add_test(NAME cli_train_walk_kill_resume_bit_identical
  COMMAND ${KILL_RESUME} 1 ${MPIEXEC_EXECUTABLE} ${EXO} random:5:2:9 -- walk
          --config ${CMAKE_CURRENT_SOURCE_DIR}/data/walk_resume.toml)
set_tests_properties(cli_train_walk_kill_resume_bit_identical PROPERTIES LABELS unit TIMEOUT 300)
add_test(NAME cli_train_walk_kill_resume_bit_identical_2ranks
  COMMAND ${KILL_RESUME} 2 ${MPIEXEC_EXECUTABLE} ${EXO} random:5:2:9 -- walk
          --config ${CMAKE_CURRENT_SOURCE_DIR}/data/walk_resume.toml)
set_tests_properties(cli_train_walk_kill_resume_bit_identical_2ranks PROPERTIES LABELS integration TIMEOUT 300)
add_test(NAME cli_train_recovery_kill_resume_bit_identical
  COMMAND ${KILL_RESUME} 1 ${MPIEXEC_EXECUTABLE} ${EXO} random:5:2:6 -- recovery --sensors imu+encoder
          --actuation sagittal --walk ${PROJECT_SOURCE_DIR}/tests/data/interim_walker
          --config ${CMAKE_CURRENT_SOURCE_DIR}/data/recovery_resume.toml)
set_tests_properties(cli_train_recovery_kill_resume_bit_identical PROPERTIES LABELS unit TIMEOUT 300)
# Refused starts are bad input (exit 2) and leave no output directory: --resume without a
# checkpoint, and [ppo] asymmetric_critic on the walking task, which has no privileged critic inputs.
add_test(NAME cli_train_refused_starts_exit_2
  COMMAND sh -c "rm -rf cli_refused_out; \"$0\" train walk --config \"$1\" --resume --out cli_refused_out 2>e1.txt; rc=$?; if test $rc -ne 2; then cat e1.txt; echo \"exit $rc, expected 2\"; exit 1; fi; grep -q 'cannot resume: no checkpoint' e1.txt || exit 1; if test -e cli_refused_out; then echo 'output directory left behind'; exit 1; fi; sed 's/^\\[ppo\\]$/[ppo]\\nasymmetric_critic = true/' \"$1\" > asym.toml; grep -q '^asymmetric_critic = true' asym.toml || exit 1; \"$0\" train walk --config asym.toml --out cli_refused_out 2>e2.txt; rc=$?; if test $rc -ne 2; then cat e2.txt; echo \"exit $rc, expected 2\"; exit 1; fi; grep -q 'asymmetric_critic = true, but this task gives the critic no privileged inputs' e2.txt || exit 1; if test -e cli_refused_out; then echo 'output directory left behind'; exit 1; fi"
  ${EXO} ${CMAKE_CURRENT_SOURCE_DIR}/data/walk_tiny.toml)
set_tests_properties(cli_train_refused_starts_exit_2 PROPERTIES LABELS unit TIMEOUT 120)
# The recovery device (issue 8): train two iterations on the walking policy snapshot, resume for a
# third (--total-samples 384 over the config's 256), run it with simulate --device and evaluate
# walk --device (an always-on device: on in every trial); bad device flags exit 2.
add_test(NAME cli_train_recovery_resume_and_simulate_device
  COMMAND sh -c "rm -rf cli_rec_out; \"$0\" train recovery --sensors imu+encoder --actuation sagittal --walk \"$2\" --config \"$1\" --out cli_rec_out > rec.txt 2>&1 || { cat rec.txt; exit 1; }; grep -q '\"iterations\": 2' cli_rec_out/metadata.json && grep -q 'sensors = \"imu+encoder\"' cli_rec_out/device.toml && \"$0\" train recovery --sensors imu+encoder --actuation sagittal --walk \"$2\" --config \"$1\" --total-samples 384 --resume --out cli_rec_out > rec.txt 2>&1 || { cat rec.txt; exit 1; }; grep -q '\"iterations\": 3' cli_rec_out/metadata.json && grep -q '\"total_samples_budget\": 384' cli_rec_out/metadata.json && grep -q '\"total_samples_from\": \"--total-samples\"' cli_rec_out/metadata.json && test $(grep -c '^[0-9]' cli_rec_out/episode_stats.csv) -eq 3 && grep -q session_recovered cli_rec_out/episode_stats.csv && \"$0\" simulate --policy \"$2\" --device cli_rec_out --duration 0.2 --json > dev.json && grep -q '\"device_active_intervals\"' dev.json && grep -q '\"exo\": \"sagittal\"' dev.json && grep -q '\"max_exo_torque_Nm\"' dev.json && rm -rf sim_dev && \"$0\" simulate --policy \"$2\" --device cli_rec_out --duration 1.5 --out sim_dev > /dev/null && head -1 sim_dev/device_gate.csv | grep -qx 't_s,fall_probability,gate_on' && test $(grep -c '^[0-9.]*,,1$' sim_dev/device_gate.csv) -ge 50 && \"$0\" evaluate walk --policy \"$2\" --device cli_rec_out --pushes 2 --warmup 0.2 --after 0.3 --json > ev.json && grep -q '\"with_device\"' ev.json && grep -q '\"saved_by_device\"' ev.json && grep -q '\"trials_device_switched_on\": 2' ev.json"
  ${EXO} ${CMAKE_CURRENT_SOURCE_DIR}/data/recovery_tiny.toml ${PROJECT_SOURCE_DIR}/tests/data/interim_walker)
# evaluate walk --push-*: pushes from another distribution, binned in four over [min, max]; bad ranges exit 2.
add_test(NAME cli_evaluate_walk_push_distribution
  COMMAND sh -c "\"$0\" evaluate walk --policy \"$1\" --pushes 2 --warmup 0.2 --after 0.3 --push-min 1000 --push-max 1200 --direction-max 180 --push-duration 0.04 --json > pd.json && grep -q '\"min_N\": 1000' pd.json && grep -q '\"duration_s\": 0.04' pd.json && grep -q '\"1000-1050\"' pd.json && grep -q '\"1150-1200\"' pd.json && \"$0\" evaluate walk --policy \"$1\" --pushes 2 --push-min 500 --push-max 400 2>e.txt; test $? -eq 2 && grep -q 'push-min = 500' e.txt && \"$0\" evaluate walk --policy \"$1\" --pushes 2 --direction-max 200 2>e.txt; test $? -eq 2 && grep -q 'direction-max = 200' e.txt"
  ${EXO} ${PROJECT_SOURCE_DIR}/tests/data/interim_walker)
# evaluate walk --push-boundary: pushes at a scale of a region's boundary, binned by scale; bad input exits 2.
add_test(NAME cli_evaluate_walk_push_boundary
  COMMAND sh -c "\"$0\" evaluate walk --policy \"$1\" --pushes 2 --warmup 0.2 --after 0.3 --push-boundary \"$2\" --boundary-scale-min 0.9 --boundary-scale-max 1.1 --direction-max 180 --json > pb.json && grep -q '\"survival_rate_by_boundary_scale\"' pb.json && grep -q '\"0.9-0.95\"' pb.json && grep -q '\"1.05-1.1\"' pb.json && grep -q '\"scale_max\": 1.1' pb.json && \"$0\" evaluate walk --policy \"$1\" --pushes 2 --push-boundary \"$2\" --boundary-scale-min 1.2 --boundary-scale-max 1.1 2>e.txt; test $? -eq 2 && grep -q 'boundary-scale-min = 1.2' e.txt && \"$0\" evaluate walk --policy \"$1\" --pushes 2 --push-boundary /nonexistent/region.json 2>e.txt; test $? -eq 2 && grep -q '/nonexistent/region.json' e.txt"
  ${EXO} ${PROJECT_SOURCE_DIR}/tests/data/interim_walker ${CMAKE_CURRENT_SOURCE_DIR}/data/boundary_1000N.json)
set_tests_properties(cli_evaluate_walk_push_distribution cli_evaluate_walk_push_boundary PROPERTIES LABELS unit)
# simulate --policy wears the exo the walker was trained wearing ([env] exo) unless --exo says otherwise.
add_test(NAME cli_simulate_policy_wears_its_training_exo
  COMMAND sh -c "rm -rf cli_exo_walker && cp -r \"$1\" cli_exo_walker && sed -i 's/^\\[env\\]$/[env]\\nexo = \"sagittal\"/' cli_exo_walker/train_config.toml && grep -q '^exo = \"sagittal\"' cli_exo_walker/train_config.toml && \"$0\" simulate --policy cli_exo_walker --duration 0.1 --json > ew.json && grep -q '\"exo\": \"sagittal\"' ew.json && \"$0\" simulate --policy cli_exo_walker --exo none --duration 0.1 --json > ew0.json && grep -q '\"exo\": \"none\"' ew0.json"
  ${EXO} ${PROJECT_SOURCE_DIR}/tests/data/interim_walker)
set_tests_properties(cli_simulate_policy_wears_its_training_exo PROPERTIES LABELS unit)
# simulate --start-phase: a clip time outside the clip's cycle, or with the standing controller, exits 2.
add_test(NAME cli_simulate_start_phase
  COMMAND sh -c "\"$0\" simulate --controller clip --start-phase 0.3 --duration 0.1 --json > sp.json && grep -q '\"fell\": false' sp.json && \"$0\" simulate --controller clip --start-phase 5 --duration 0.1 2>e.txt; test $? -eq 2 && grep -q 'start-phase = 5' e.txt && \"$0\" simulate --controller stand --start-phase 0.1 2>e.txt; test $? -eq 2 && grep -q 'start-phase' e.txt"
  ${EXO})
set_tests_properties(cli_simulate_start_phase PROPERTIES LABELS unit)
add_test(NAME cli_train_recovery_bad_input_exits_2
  COMMAND sh -c "\"$0\" train recovery --sensors gps --actuation sagittal --out cli_rec_bad 2>e.txt; test $? -eq 2 && grep -q \"'gps'\" e.txt && test ! -e cli_rec_bad && \"$0\" train recovery --sensors imu --actuation sagittal+frontal --walk /nonexistent/walk --out cli_rec_bad 2>e.txt; test $? -eq 2 && grep -q /nonexistent/walk e.txt && test ! -e cli_rec_bad && \"$0\" simulate --device /nonexistent/dev 2>e.txt; test $? -eq 2 && grep -q /nonexistent/dev e.txt"
  ${EXO})
set_tests_properties(cli_train_recovery_resume_and_simulate_device cli_train_recovery_bad_input_exits_2
  PROPERTIES LABELS unit TIMEOUT 300)
# exoguard tune / scale / analyze floquet (issue 10).
add_test(NAME cli_tune_bad_parameter_path_exits_2
  COMMAND sh -c "sed 's/human.body.abdomen.com_m.x/model.contact.stifness/' \"$1\" > tune_bad.toml && \"$0\" tune --config tune_bad.toml --out cli_tune_bad 2>tune_err.txt; rc=$?; grep -q 'parameter.*path' tune_err.txt && grep -q 'model.contact.stifness' tune_err.txt && grep -q 'tune_bad.toml' tune_err.txt && test $rc -eq 2 && test ! -e cli_tune_bad"
  ${EXO} ${PROJECT_SOURCE_DIR}/configs/tune_trunk_com_vs_winter_moments.toml)
add_test(NAME cli_analyze_floquet_rimless_wheel
  COMMAND sh -c "\"$0\" analyze floquet --system rimless_wheel --json > fq.json && grep -q '\"max_floquet_multiplier\": 0.68117' fq.json" ${EXO})
add_test(NAME cli_scale_winter_table_a1
  COMMAND sh -c "rm -rf cli_scale_out; \"$0\" scale --markers \"$1\" --mass 56.7 --height 1.62 --out cli_scale_out --no-figures --json > scale.json && grep -q '\"pearson_r\"' scale.json && \"$0\" simulate --model cli_scale_out/model.toml --duration 0.1 --json | grep -q '\"fell\": false'"
  ${EXO} ${PROJECT_SOURCE_DIR}/reference_data/winter2009_tableA1/tableA1_markers.csv)
# tune's model_tuned.toml is the tuned model: --model-config builds it back with tune's best values
# (a model.* and a human.* parameter), simulate runs on it, and a misspelt key exits 2 naming it.
add_test(NAME cli_tune_model_config_roundtrip
  COMMAND sh -c "set -e; rm -rf rt; \"$0\" tune --config \"$1\" --out rt --no-figures > t.txt; grep -q 'human_file = \"human_tuned.toml\"' rt/model_tuned.toml; \"$0\" model --model-config rt/model_tuned.toml --json > m.json; python3 \"$2\" rt/tune_result.json m.json; \"$0\" simulate --controller stand --duration 0.1 --model-config rt/model_tuned.toml --exo sagittal --json | grep -q '\"fell\": false'; printf '[model.contact]\\nstifness = 1e6\\n' > bad.toml; rc=0; \"$0\" model --model-config bad.toml 2>e.txt || rc=$?; test $rc -eq 2; grep -q 'bad.toml:2' e.txt; grep -q stifness e.txt"
  ${EXO} ${CMAKE_CURRENT_SOURCE_DIR}/data/tune_model_roundtrip.toml ${CMAKE_CURRENT_SOURCE_DIR}/check_model_tuned.py)
set_tests_properties(cli_tune_bad_parameter_path_exits_2 cli_analyze_floquet_rimless_wheel cli_scale_winter_table_a1
  cli_tune_model_config_roundtrip PROPERTIES LABELS unit)
# Stability regions (issue 9): the same region with 1 and 2 MPI ranks (directions spread over the ranks).
add_test(NAME cli_stability_1_and_2_ranks
  COMMAND sh -c "set -e; A='stability --policy '\"$2\"' --device none --directions 4 --resolution 200 --max 800 --warmup 0 --settle 1.2 --threads 1 --json'; \"$1\" $A > stab1.json; \"$0\" --allow-run-as-root --oversubscribe -n 2 \"$1\" $A > stab2.json 2> stab2.err || { cat stab2.err; exit 1; }; grep -q '\"ranks\": 2' stab2.json; grep -q '\"ranks\": 1' stab1.json; grep -A1 direction_deg stab1.json > r1.txt; grep -A1 direction_deg stab2.json > r2.txt; test -s r1.txt; cmp r1.txt r2.txt; grep '\"area_N2\"' stab1.json > a1.txt; grep '\"area_N2\"' stab2.json > a2.txt; cmp a1.txt a2.txt; grep -E '\"(count|min|median|p95|max|settle_s)\":' stab1.json > d1.txt; grep -E '\"(count|min|median|p95|max|settle_s)\":' stab2.json > d2.txt; grep -q '\"settle_s\": 1.2' d1.txt; cmp d1.txt d2.txt; grep -A2 '\"simulated_seconds\"' stab1.json > s1.txt; grep -A2 '\"simulated_seconds\"' stab2.json > s2.txt; grep -q survived s1.txt; cmp s1.txt s2.txt"
  ${MPIEXEC_EXECUTABLE} ${EXO} ${PROJECT_SOURCE_DIR}/tests/data/interim_walker)
set_tests_properties(cli_stability_1_and_2_ranks PROPERTIES LABELS integration TIMEOUT 300)
# stability --onsets K: K regions, each onset's fields and the areas' summary; a bad count exits 2.
add_test(NAME cli_stability_onsets
  COMMAND sh -c "set -e; rm -rf cli_onsets; \"$0\" stability --device none --directions 3 --resolution 200 --max 1200 --settle 1 --threads 1 --onsets 2 --out cli_onsets --json > on.json; test $(grep -c '\"warmup_s\"' on.json) -eq 2; grep -q '\"area_N2_over_onsets\"' on.json; grep -q '\"wall_seconds_all_onsets\"' on.json; test -s cli_onsets/region.csv; test -s cli_onsets/region_onset2.csv; set +e; \"$0\" stability --onsets 21 2>e.txt; test $? -eq 2 && grep -q 'onsets' e.txt"
  ${EXO})
set_tests_properties(cli_stability_onsets PROPERTIES LABELS unit TIMEOUT 300)
# studies/region_change.py on two `stability --onsets 2` outputs: a region against itself changes by 0 % in
# every direction; onset 1's area x 1.1 gives +10 % and a mean of +5 %; pushes at other times exit 2.
add_test(NAME cli_region_change_tool
  COMMAND sh -c "set -e; rm -rf rc_a rc_b; \"$0\" stability --device none --directions 3 --resolution 200 --max 1200 --settle 1 --threads 1 --onsets 2 --out rc_a > /dev/null; \"$1\" rc_a rc_a > same.txt; grep -q 'mean +0.0 +- 0.0 %' same.txt; grep -q '0 better, 0 worse, 6 the same' same.txt; cp -r rc_a rc_b; python3 -c 'import json,sys; p=sys.argv[1]; d=json.load(open(p)); d[\"onsets\"][0][\"area_N2\"]*=1.1; json.dump(d,open(p,\"w\"))' rc_b/region.json; \"$1\" rc_a rc_b > up.txt; grep -q '+10.0 %' up.txt; grep -q 'mean +5.0' up.txt; python3 -c 'import json,sys; p=sys.argv[1]; d=json.load(open(p)); d[\"onsets\"][1][\"push_time_s\"]+=0.002; json.dump(d,open(p,\"w\"))' rc_b/region.json; set +e; \"$1\" rc_a rc_b 2>e.txt; test $? -eq 2 && grep -q 'not paired' e.txt"
  ${EXO} ${PROJECT_SOURCE_DIR}/studies/region_change.py)
set_tests_properties(cli_region_change_tool PROPERTIES LABELS unit TIMEOUT 300)
# validate --timing-onsets / --design-onsets: a count outside [1, 20] exits 2 naming the flag, before any simulation.
add_test(NAME cli_validate_onsets_bad_counts_exit_2
  COMMAND sh -c "rm -rf cli_val_onsets; \"$0\" validate --suite design --design-onsets 21 --out cli_val_onsets 2>e.txt; test $? -eq 2 && grep -q 'design-onsets' e.txt && test ! -e cli_val_onsets && \"$0\" validate --suite timing --timing-onsets 0 --out cli_val_onsets 2>e.txt; test $? -eq 2 && grep -q 'timing-onsets' e.txt && test ! -e cli_val_onsets"
  ${EXO})
set_tests_properties(cli_validate_onsets_bad_counts_exit_2 PROPERTIES LABELS unit)
# The fall dataset and predictor (issue 7): bad input exits 2; 2 ranks write what 1 rank writes.
add_test(NAME cli_fall_predictor_bad_input_exits_2
  COMMAND sh -c "rm -f cli_falls_bad.csv; \"$0\" dataset falls --samples 0 --policy standing --out cli_falls_bad.csv 2>e1.txt; test $? -eq 2 && grep -q 'samples = 0' e1.txt && test ! -e cli_falls_bad.csv && \"$0\" train predictor --sensors elbow --data x.csv --out y 2>e2.txt; test $? -eq 2 && grep -q elbow e2.txt && \"$0\" evaluate predictor /nonexistent/pred 2>e3.txt; test $? -eq 2 && grep -q /nonexistent/pred e3.txt" ${EXO})
set_tests_properties(cli_fall_predictor_bad_input_exits_2 PROPERTIES LABELS unit)
add_test(NAME cli_dataset_falls_2ranks
  COMMAND sh -c "rm -f cli_falls1.csv cli_falls2.csv; F='dataset falls --samples 8 --observations-per-push 2 --policy standing --push-onset 0.1 0.2 --horizon 0.4 --observe-window 0.2 --quiet'; \"$1\" $F --out cli_falls1.csv > /dev/null && \"$0\" --allow-run-as-root --oversubscribe -n 2 \"$1\" $F --out cli_falls2.csv > o2.txt && grep -q 'on 2 ranks' o2.txt && test $(wc -l < cli_falls2.csv) -eq 11 && tail -n +3 cli_falls1.csv > falls_a.txt && tail -n +3 cli_falls2.csv > falls_b.txt && cmp falls_a.txt falls_b.txt"
  ${MPIEXEC_EXECUTABLE} ${EXO})
set_tests_properties(cli_dataset_falls_2ranks PROPERTIES LABELS integration TIMEOUT 120)
# exoguard evaluate task: the walking policy's mean action on its training task (episode lengths,
# reward terms); an out-of-range assistant level exits 2.
add_test(NAME cli_evaluate_task
  COMMAND sh -c "\"$0\" evaluate task --policy \"$1\" --episodes 1 --json > task.json && grep -q '\"mean_episode_s\"' task.json && grep -q '\"pose\"' task.json && grep -q '\"pose_error_rms_deg_by_coordinate\"' task.json && grep -q '\"mirror_asymmetry_rms_deg\"' task.json && grep -q '\"knee_flexion_l\"' task.json && grep -q '\"episodes\": 1' task.json && \"$0\" evaluate task --policy \"$1\" --assist 1.5 2>task_err.txt; test $? -eq 2 && grep -q 'assist = 1.5' task_err.txt"
  ${EXO} ${PROJECT_SOURCE_DIR}/tests/data/interim_walker)
set_tests_properties(cli_evaluate_task PROPERTIES LABELS unit)
# exoguard validate --trials (issue 5): the policy's trial from several start phases, the spread of
# every check in trials_summary.json; bad counts and experiment-only selections exit 2.
add_test(NAME cli_validate_trials
  COMMAND sh -c "rm -rf cli_val_trials; \"$0\" validate --policy \"$1\" --trials 2 --suite gait_cycle --no-figures --out cli_val_trials > vt.txt 2>&1; rc=$?; test $rc -le 1 || { cat vt.txt; exit 1; }; grep -q '\"num_trials\": 2' cli_val_trials/trials_summary.json && test -s cli_val_trials/metrics.json && test -s cli_val_trials/trials/phase_50/metrics.json && grep -q gait_cycle.left.strides cli_val_trials/trials_summary.csv && test -s cli_val_trials/reference_clip/metrics.json && grep -q '\"baseline_label\": \"the clip\"' cli_val_trials/trials_summary.json && grep -q 'baseline_value,baseline_pass' cli_val_trials/trials_summary.csv && grep -q phase_50/index.html cli_val_trials/trials_summary.html && \"$0\" validate --policy \"$1\" --trials 0 --out cli_val_bad 2>vt_err.txt; test $? -eq 2 && grep -q 'trials = 0' vt_err.txt && test ! -e cli_val_bad && \"$0\" validate --policy \"$1\" --trials 2 --suite stability --out cli_val_bad 2>vt_err.txt; test $? -eq 2 && grep -q 'experiments' vt_err.txt && test ! -e cli_val_bad"
  ${EXO} ${PROJECT_SOURCE_DIR}/tests/data/interim_walker)
set_tests_properties(cli_validate_trials PROPERTIES LABELS unit TIMEOUT 300)
# The shipped walker is the default (issue 5): with trained/walk under the data root, simulate and
# validate use it unless told otherwise (--controller, --clip, --motion); without one, simulate
# tracks the clip and validate's policy-only flags exit 2.
add_test(NAME cli_shipped_walker_is_the_default
  COMMAND sh -c "set -e; rm -rf cli_root cli_root0; mkdir -p cli_root/trained cli_root0; for d in model reference_data; do ln -s \"$2/$d\" cli_root/$d; ln -s \"$2/$d\" cli_root0/$d; done; cp -r \"$1\" cli_root/trained/walk; EXOGUARD_DATA_DIR=cli_root \"$0\" simulate --duration 0.1 --json > d1.json; grep -q '\"controller\": \"policy:cli_root/trained/walk\"' d1.json; EXOGUARD_DATA_DIR=cli_root \"$0\" simulate --controller clip --duration 0.1 --json > d2.json; grep -q '\"controller\": \"clip\"' d2.json; EXOGUARD_DATA_DIR=cli_root0 \"$0\" simulate --duration 0.1 --json > d3.json; grep -q '\"controller\": \"clip\"' d3.json; rc=0; \"$0\" simulate --policy \"$1\" --controller stand --duration 0.1 2>/dev/null || rc=$?; test $rc -eq 2; rc=0; EXOGUARD_DATA_DIR=cli_root \"$0\" validate --clip --trials 2 --out cli_val_clip 2>d4.txt || rc=$?; test $rc -eq 2; grep -q 'trials = 2' d4.txt; test ! -e cli_val_clip; rc=0; EXOGUARD_DATA_DIR=cli_root0 \"$0\" validate --model \"$2/model/data/kima_human.toml\" --out cli_val_clip 2>d5.txt || rc=$?; test $rc -eq 2; grep -q 'needs a walking policy' d5.txt; test ! -e cli_val_clip"
  ${EXO} ${PROJECT_SOURCE_DIR}/tests/data/interim_walker ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_shipped_walker_is_the_default PROPERTIES LABELS unit)

# [env] phase_sync = "touchdown" in a policy's train_config.toml: simulate resets the phase at the
# walker's landings and says how often; with the clock (the shipped walker) it reports no resets.
add_test(NAME cli_simulate_reports_phase_resets
  COMMAND sh -c "set -e; rm -rf ps; mkdir ps; cp \"$1/policy.exgp\" ps/; sed 's/^exo = /phase_sync = \"touchdown\"\\nexo = /' \"$1/train_config.toml\" > ps/train_config.toml; grep -q '^phase_sync = \"touchdown\"' ps/train_config.toml; \"$0\" simulate --policy ps --duration 3 --json > ps.json; python3 -c 'import json,sys; j=json.load(open(sys.argv[1])); assert j[\"phase_resets\"] >= 3 and j[\"phase_resets_skipped\"] >= 0, j' ps.json; \"$0\" simulate --policy \"$1\" --duration 0.5 --json > clock.json; ! grep -q phase_resets clock.json"
  ${EXO} ${PROJECT_SOURCE_DIR}/trained/walk)
set_tests_properties(cli_simulate_reports_phase_resets PROPERTIES LABELS unit)

# The integrator: --integrator/--substep choose it, a walker's [env] integrator/substep is its
# default, simulate --json says which ran and validate's motion names it; a sub-step that does not
# divide 2 ms exits 2 naming it.
add_test(NAME cli_simulate_integrator
  COMMAND sh -c "set -e; \"$0\" simulate --controller stand --duration 0.2 --json > d.json; grep -q '\"integrator\": \"semi_explicit_euler\"' d.json; \"$0\" simulate --controller stand --duration 0.2 --integrator implicit_damping_euler --substep 0.002 --json > i.json; grep -q '\"integrator\": \"implicit_damping_euler\"' i.json; grep -q '\"substep_s\": 0.002' i.json; grep -q '\"fell\": false' i.json; rm -rf pi; mkdir pi; cp \"$1/policy.exgp\" pi/; sed 's/^exo = /integrator = \"implicit_damping_euler\"\\nsubstep = 0.001\\nexo = /' \"$1/train_config.toml\" > pi/train_config.toml; \"$0\" simulate --policy pi --duration 0.1 --json > p.json; grep -q '\"integrator\": \"implicit_damping_euler\"' p.json; grep -q '\"substep_s\": 0.001' p.json; rc=0; \"$0\" validate --policy pi --trials 1 --suite gait_cycle --no-figures --out val > v.txt 2>&1 || rc=$?; test $rc -le 1; grep -q 'simulated by implicit_damping_euler at 1 ms' val/metrics.json; rc=0; \"$0\" simulate --controller stand --duration 0.1 --substep 0.0007 2>e.txt || rc=$?; test $rc -eq 2; grep -q 'substep' e.txt"
  ${EXO} ${PROJECT_SOURCE_DIR}/trained/walk)
set_tests_properties(cli_simulate_integrator PROPERTIES LABELS unit)

# studies/hip_authority.sh: a held +30 N m flexes both hips and the walker's own hip torque answers
# against it; a held 0 N m changes nothing (the two walks are the same); a missing policy exits 2.
add_test(NAME cli_hip_authority_tool
  COMMAND sh -c "set -e; \"$0\" \"$2\" \"$1\" \"$3\" 30 > auth30.json; \"$0\" \"$2\" \"$1\" \"$3\" 0 > auth0.json; python3 -c 'import json,sys; a=json.load(open(sys.argv[1])); z=json.load(open(sys.argv[2])); h=[a[k] for k in (\"hip_l\",\"hip_r\")]; assert all(x[\"dq_mean_deg\"] > 1 and x[\"own_torque_change_mean_Nm\"] < -10 and abs(x[\"exo_mean_Nm\"] - 30) < 1 for x in h), a; assert all(z[k][\"dq_mean_deg\"] == 0 and z[k][\"own_torque_change_mean_Nm\"] == 0 and z[k][\"exo_mean_Nm\"] == 0 for k in (\"hip_l\",\"hip_r\")), z' auth30.json auth0.json; set +e; \"$0\" /nonexistent/walker \"$1\" 2>e.txt; test $? -eq 2 && grep -q /nonexistent/walker e.txt"
  ${PROJECT_SOURCE_DIR}/studies/hip_authority.sh ${EXO} ${PROJECT_SOURCE_DIR}/trained/walk ${PROJECT_SOURCE_DIR}/trained/recovery-imu+encoder-sagittal)
set_tests_properties(cli_hip_authority_tool PROPERTIES LABELS unit TIMEOUT 300)
# studies/paired_probe_table.py: the union of two devices' saves on the same pushes ({1, 2} and {2, 3}
# save 3 of the walker's falls); files of other pushes, or without the paired part, exit 2.
add_test(NAME cli_paired_probe_table_tool
  COMMAND sh -c "set -e; python3 -c 'import json; mk=lambda s, seed=7: {\"policy\": \"w\", \"seed\": seed, \"pushes\": 10, \"push_distribution\": {\"a\": 1}, \"survival_rate\": 0.6, \"with_device\": {\"survival_rate\": 0.7, \"saved_by_device\": [{\"trial\": t} for t in s], \"lost_with_device\": [{\"trial\": 9}], \"mcnemar_exact_p\": 0.62}}; json.dump(mk([1, 2]), open(\"pa.json\", \"w\")); json.dump(mk([2, 3]), open(\"pb.json\", \"w\")); json.dump(mk([1], 8), open(\"pc.json\", \"w\")); json.dump({\"survival_rate\": 0.6}, open(\"pd.json\", \"w\"))'; python3 \"$0\" pa.json pb.json > t.txt; grep -q 'saves 3 of the 4 falls' t.txt; grep -q '| pa | 60 % | 70 % | 2 | 1 | 0.62 |' t.txt; set +e; python3 \"$0\" pa.json pc.json 2>e.txt; test $? -eq 2 && grep -q 'pc.json: not the pushes' e.txt || exit 1; python3 \"$0\" pd.json 2>e.txt; test $? -eq 2 && grep -q 'with_device' e.txt"
  ${PROJECT_SOURCE_DIR}/studies/paired_probe_table.py)
set_tests_properties(cli_paired_probe_table_tool PROPERTIES LABELS unit)
# studies/snapshot_scores_table.py on copies of two snapshots of the quarter-gain fine-tune
# (tests/data/studies/README.md), the second without its metadata.json (its scores): a row each
# (that one "not scored") and one for the reference (a copy of the first, so that shipping another
# walker does not change the test); a missing directory exits 2.
add_test(NAME cli_snapshot_scores_table_tool
  COMMAND sh -c "set -e; rm -rf snaps; mkdir snaps; cp -r \"$1/snapshots/5700\" \"$1/snapshots/5800\" snaps/; test ! -e snaps/5800/metadata.json; rm -rf ref; mkdir ref; cp -r snaps/5700 ref/walk; python3 \"$0\" snaps --reference ref/walk > s.txt; test $(grep -c '^| [0-9]* |' s.txt) -eq 2; grep -q '^| 5700 | 60 s | 92.0 % | 100.0 % | 14.75 |' s.txt; grep -q '^| 5800 | not scored |' s.txt; grep -q 'ref/walk | 60 s | 92.0 %' s.txt; set +e; python3 \"$0\" /nonexistent/snaps 2>e.txt; test $? -eq 2 && grep -q /nonexistent/snaps e.txt"
  ${PROJECT_SOURCE_DIR}/studies/snapshot_scores_table.py ${PROJECT_SOURCE_DIR}/tests/data/studies/walk-finetune-exo-hip025-training)
set_tests_properties(cli_snapshot_scores_table_tool PROPERTIES LABELS unit)
# studies/walker_check_survey.py on copies of two trials-4 summaries of the quarter-gain
# fine-tune (hip range medians +26.8 / +22.9 % and +34.0 / +25.8 %, 6 of 16 leg-trials inside
# the band): the medians over the two, the share inside, each check's share of snapshots passing it
# in every trial; a tree without summaries and a malformed summary exit 2 naming them.
add_test(NAME cli_walker_check_survey_tool
  COMMAND sh -c "set -e; rm -rf tr; for i in 5700 5800; do mkdir -p tr/runA/snapshots/$i; cp \"$1/snapshots/$i/validate_trials4_summary.json\" tr/runA/snapshots/$i/; done; python3 \"$0\" tr > s.txt; grep -q '^| runA | 2 | +30.4 / +24.3 % | 38 % | 0 % |' s.txt; grep -q '^| all | 2 |' s.txt; grep -q '^| joint_angles.left.hip_range_error | 0 of 2 (0 %) |' s.txt; grep -q '^| every check | 0 of 2 (0 %) |' s.txt; set +e; python3 \"$0\" /nonexistent/trained 2>e.txt; test $? -eq 2 && grep -q /nonexistent/trained e.txt || exit 1; echo '{}' > tr/runA/snapshots/5800/validate_trials4_summary.json; python3 \"$0\" tr 2>e.txt; test $? -eq 2 && grep -q 5800/validate_trials4_summary.json e.txt"
  ${PROJECT_SOURCE_DIR}/studies/walker_check_survey.py ${PROJECT_SOURCE_DIR}/tests/data/studies/walk-finetune-exo-hip025-training)
set_tests_properties(cli_walker_check_survey_tool PROPERTIES LABELS unit)
# studies/trials8_table.py on two 8-start-phase summaries (walker v3 17.12 checks per trial,
# foot placement Hof 0 of 8; the symmetry-loss snapshot 7500 18.38, one trial passing all): a row
# each and their mean; a malformed summary exits 2 naming it.
add_test(NAME cli_trials8_table_tool
  COMMAND sh -c "set -e; r=\"$1\"; python3 \"$0\" \"$r/reference-v3/validate_trials8_summary.json\" \"$r/snapshots/7500/validate_trials8_summary.json\" > t.txt; grep -q '^| reference-v3 | 17.12 | 0 of 8 | 2 of 8, 5.1 cm | 0 of 8, 6.8 cm |' t.txt; grep -q '^| 7500 | 18.38 | 1 of 8 |' t.txt; grep -q 'over the 2 rows: 17.75' t.txt; echo '{}' > bad.json; set +e; python3 \"$0\" bad.json 2>e.txt; test $? -eq 2 && grep -q bad.json e.txt"
  ${PROJECT_SOURCE_DIR}/studies/trials8_table.py ${PROJECT_SOURCE_DIR}/tests/data/studies/walk-finetune-exo-symloss4-training)
set_tests_properties(cli_trials8_table_tool PROPERTIES LABELS unit)

# exoguard dataset pack: a 6-sample dataset (rollouts of 2) packs its first 4 samples (whole groups
# of --observations-per-push 4) as part000, `zcat` of the parts is the file's first 7 lines, a
# second pack finds nothing new; resumed to 8 samples it packs 4..7 as part001 and the parts give
# the whole file back; a line still being written is left out. A missing dataset and a bad count
# exit 2 naming them; parts of another dataset exit 1 and write nothing.
add_test(NAME cli_dataset_pack
  COMMAND sh -c "set -e; rm -rf falls.csv parts parts2 other.csv; F='dataset falls --observations-per-push 2 --policy standing --push-onset 0.1 0.2 --horizon 0.4 --observe-window 0.2 --quiet --out falls.csv'; \"$0\" $F --samples 6 > /dev/null; \"$0\" dataset pack falls.csv parts > p1.txt; grep -q 'parts/part000.csv.gz: samples 0..3' p1.txt || { cat p1.txt; exit 1; }; zcat parts/part*.csv.gz > z1.txt; head -n 7 falls.csv > h1.txt; cmp z1.txt h1.txt; \"$0\" dataset pack falls.csv parts > p2.txt; grep -q 'nothing new (4 samples packed)' p2.txt; \"$0\" $F --samples 8 > /dev/null; test $(wc -l < falls.csv) -eq 11; \"$0\" dataset pack falls.csv parts --observations-per-push 2 > p3.txt; grep -q 'parts/part001.csv.gz: samples 4..7' p3.txt || { cat p3.txt; exit 1; }; zcat parts/part*.csv.gz | cmp - falls.csv; cp falls.csv growing.csv; printf '8,0,0.1' >> growing.csv; \"$0\" dataset pack growing.csv parts2 --observations-per-push 2 > /dev/null; zcat parts2/part*.csv.gz | cmp - falls.csv; set +e; \"$0\" dataset pack missing.csv parts 2>e.txt; test $? -eq 2 && grep -q 'missing.csv' e.txt || exit 1; \"$0\" dataset pack falls.csv parts --observations-per-push 0 2>e.txt; test $? -eq 2 && grep -q 'observations-per-push = 0' e.txt || exit 1; sed '5s/,/;/' falls.csv > other.csv; \"$0\" dataset pack other.csv parts 2>e.txt; test $? -eq 1 && grep -q 'does not hold a prefix of other.csv' e.txt || exit 1; test $(ls parts | wc -l) -eq 2"
  ${EXO})
set_tests_properties(cli_dataset_pack PROPERTIES LABELS unit TIMEOUT 120)
# exoguard policy score / policy ship: bad input exits 2 naming the file or flag before any scoring
# (which takes minutes) and leaves nothing behind: a directory without policy.exgp, a snapshot
# without policy.exgp, an iteration the run's log.csv has no row for, a --dest whose folder does not
# exist, a missing --command.
add_test(NAME cli_policy_bad_input_exits_2
  COMMAND sh -c "rm -rf snap run out; mkdir -p snap run out; cp \"$1/policy.exgp\" \"$1/train_config.toml\" snap/; printf 'iteration,samples,wall_time_s\\n1,2048,5.1\\n2,4096,10.2\\n' > run/log.csv; \"$0\" policy score out 2>e.txt; test $? -eq 2 && grep -q 'out/policy.exgp: no such file' e.txt || exit 1; test -z \"$(ls -A out)\" || exit 1; \"$0\" policy ship /nonexistent/snap --run run --iteration 2 --command c --dest out/walk 2>e.txt; test $? -eq 2 && grep -q '/nonexistent/snap/policy.exgp' e.txt || exit 1; \"$0\" policy ship snap --run run --iteration 5 --command c --dest out/walk 2>e.txt; test $? -eq 2 && grep -q -- '--iteration 5: run/log.csv has no row for it' e.txt || exit 1; \"$0\" policy ship snap --run run --iteration 2 --command c --dest nowhere/walk 2>e.txt; test $? -eq 2 && grep -q -- '--dest nowhere/walk: the folder nowhere does not exist' e.txt || exit 1; \"$0\" policy ship snap --run run --iteration 2 --dest out/walk 2>e.txt; test $? -eq 2 && grep -q -- '--command' e.txt || exit 1; test -z \"$(ls -A out)\" && test ! -e nowhere"
  ${EXO} ${PROJECT_SOURCE_DIR}/tests/data/interim_walker)
# exoguard predictor ship: an unknown or repeated sensor set, a negative --max-train, a data folder
# without parts and a working directory without trained/ exit 2 naming them.
add_test(NAME cli_predictor_ship_bad_input_exits_2
  COMMAND sh -c "rm -rf trained nodata; \"$0\" predictor ship --sets elbow 2>e.txt; test $? -eq 2 && grep -q \"'elbow'\" e.txt || exit 1; \"$0\" predictor ship --sets imu imu 2>e.txt; test $? -eq 2 && grep -q \"'imu' given twice\" e.txt || exit 1; \"$0\" predictor ship --max-train -1 2>e.txt; test $? -eq 2 && grep -q 'max-train = -1' e.txt || exit 1; \"$0\" predictor ship --data-dir nodata 2>e.txt; test $? -eq 2 && grep -q 'no folder trained/' e.txt || exit 1; mkdir -p trained nodata; \"$0\" predictor ship --data-dir nodata 2>e.txt; test $? -eq 2 && grep -q -- '--data-dir nodata: no part' e.txt || exit 1; test -z \"$(ls -A trained)\""
  ${EXO})
# exoguard device ship: a run without device.toml, a device.toml without sensors, and a bad
# --pushes exit 2 naming them before any scoring, and leave no temporary directory behind.
add_test(NAME cli_device_ship_bad_input_exits_2
  COMMAND sh -c "rm -rf run out; mkdir -p run out; \"$0\" device ship run --command c --dest out/dev 2>e.txt; test $? -eq 2 && grep -q 'run/device.toml: no such file' e.txt || exit 1; printf '[env]\\nactuation = \"sagittal\"\\n' > run/device.toml; \"$0\" device ship run --command c --dest out/dev 2>e.txt; test $? -eq 2 && grep -q 'run/device.toml: \\[env\\] has no sensors or actuation' e.txt || exit 1; \"$0\" device ship run --command c --pushes 0 2>e.txt; test $? -eq 2 && grep -q 'pushes = 0' e.txt || exit 1; test -z \"$(ls -A out)\""
  ${EXO})
set_tests_properties(cli_policy_bad_input_exits_2 cli_predictor_ship_bad_input_exits_2 cli_device_ship_bad_input_exits_2
  PROPERTIES LABELS unit)

# exoguard device ship on a two-iteration device of the interim walker (recovery_tiny.toml) that
# holds a push boundary (the shipped default device's, appended to its device.toml): it ships as
# trained/recovery-imu+encoder-sagittal under the working directory, replacing what was there,
# scored with the walker it was trained with (not the shipped default), with both paired scores, the torques suite and metadata.json's keys; the scores name the shipped
# directory, not the temporary one, and no temporary directory is left.
add_test(NAME cli_device_ship
  COMMAND sh -c "set -e; rm -rf run trained; d=trained/recovery-imu+encoder-sagittal; mkdir -p $d; touch $d/old_file; \"$0\" train recovery --sensors imu+encoder --actuation sagittal --walk \"$1\" --config \"$2\" --out run > train.txt 2>&1 || { cat train.txt; exit 1; }; grep '^push_boundary_\\(directions_deg\\|N\\) = ' \"$3/device.toml\" >> run/device.toml; sed -i 's/^push_boundary_scale_min = .*/push_boundary_scale_min = 0.8/; s/^push_boundary_scale_max = .*/push_boundary_scale_max = 1.2/' run/device.toml; \"$0\" device ship run --command 'the tiny run' --pushes 2 > ship.txt 2>&1 || { cat ship.txt; exit 1; }; grep -q \"shipped $d\" ship.txt; test ! -e $d/old_file; test \"$(ls -A trained)\" = recovery-imu+encoder-sagittal; test -s $d/policy.exgp; test -s $d/training_metadata.json; test -s $d/validate_torques/metrics.json; grep -q '\"with_device\"' $d/evaluate_walk_device_seed1.json; grep -q '\"survival_rate_by_boundary_scale\"' $d/evaluate_walk_device_own_pushes_seed1.json; ! grep -rqF 'trained/.recovery.' $d; python3 -c 'import json,sys; m=json.load(open(sys.argv[1])); keys=[\"what\",\"sensors\",\"actuation\",\"gate\",\"walking_policy\",\"fall_predictor\",\"training_command\",\"training\",\"training_wall_time_s\",\"commit_at_shipping\",\"shipped_utc\",\"scores\",\"score_commands\",\"score_wall_time_s\",\"score_note\"]; assert list(m) == keys, list(m); assert m[\"training_command\"] == \"the tiny run\"; assert all(\"--policy \" + m[\"walking_policy\"] + \" \" in c for c in m[\"score_commands\"]), m[\"score_commands\"]; assert m[\"training\"][\"iterations\"] == 2; s=m[\"scores\"]; assert s[\"evaluate_walk_device_seed1\"][\"pushes\"] == 2 and s[\"validate_torques\"][\"checks\"], s; c=m[\"score_commands\"][1]; assert \"--push-boundary trained/recovery-imu+encoder-sagittal/own_push_boundary.json --boundary-scale-min 0.8 --boundary-scale-max 1.2 --json\" in c, c' $d/metadata.json"
  ${EXO} ${PROJECT_SOURCE_DIR}/tests/data/interim_walker ${CMAKE_CURRENT_SOURCE_DIR}/data/recovery_tiny.toml ${PROJECT_SOURCE_DIR}/trained/recovery-imu+encoder-sagittal)
set_tests_properties(cli_device_ship PROPERTIES LABELS unit TIMEOUT 300)
# simulate --out writes the motion for the 3-D viewer (validation/viewer/README.md): 50 Hz frames of
# 19 bodies (the human's 16, the exo's 3: the shipped walker wears it), unit quaternions, the pelvis
# walking forward, the feet carrying the weight, the push at its time and the viewer's files.
add_test(NAME cli_simulate_motion_bodies
  COMMAND sh -c "rm -rf mb; \"$0\" simulate --policy \"$1\" --duration 1 --push magnitude=150,direction=0,start=0.5,duration=0.05 --out mb > /dev/null || exit 1; python3 \"$2\" mb 1 19 0.5 0"
  ${EXO} ${PROJECT_SOURCE_DIR}/trained/walk ${CMAKE_CURRENT_SOURCE_DIR}/check_motion_bodies.py)
# validate puts the walking policy's trial (20 s, the first push 75 N forward at 4 s) into
# REPORT/viewer/ and links it from index.html.
add_test(NAME cli_validate_writes_viewer
  COMMAND sh -c "rm -rf rep; rc=0; \"$0\" validate --policy \"$1\" --suite gait_cycle --no-figures --quiet --out rep > v.txt 2>&1 || rc=$?; test $rc -le 1 || { cat v.txt; exit 1; }; grep -q 'href=\"viewer/viewer.html\"' rep/index.html || exit 1; python3 \"$2\" rep/viewer 20 19 4 0"
  ${EXO} ${PROJECT_SOURCE_DIR}/trained/walk ${CMAKE_CURRENT_SOURCE_DIR}/check_motion_bodies.py)
set_tests_properties(cli_simulate_motion_bodies cli_validate_writes_viewer PROPERTIES LABELS unit)
# The stability and torques suites show one push with and without the device in the 3-D viewer.
add_test(NAME cli_validate_suite_viewers
  COMMAND sh -c "rm -rf rep; rc=0; \"$0\" validate --policy \"$1\" --device \"$2\" --suite stability --suite torques --stability-directions 4 --stability-onsets 1 --stability-resolution 200 --torque-trials 2 --no-figures --quiet --out rep > v.txt 2>&1 || rc=$?; test $rc -le 1 || { cat v.txt; exit 1; }; python3 \"$3\" rep viewer_stability && python3 \"$3\" rep viewer_torques"
  ${EXO} ${PROJECT_SOURCE_DIR}/trained/walk ${PROJECT_SOURCE_DIR}/trained/recovery-imu+encoder-sagittal ${CMAKE_CURRENT_SOURCE_DIR}/check_suite_viewer.py)
set_tests_properties(cli_validate_suite_viewers PROPERTIES LABELS integration TIMEOUT 600)
# The viewer in headless Chromium from file://: no errors, a canvas that is not blank, the slider
# moves the person, and a pushed walk with the recovery device beside the same push without it.
# Its screenshots (viewer_t0.png, viewer_t1.png at the push, viewer_pair.png) stay in its work
# folder. Skipped (77) without Chromium (tools/install_deps.sh installs it).
find_program(EXOGUARD_CHROMIUM NAMES chromium chromium-browser google-chrome)
add_test(NAME cli_viewer_headless_chromium
  COMMAND sh -c "rm -rf vw vw0; p='magnitude=150,direction=0,start=0.5,duration=0.05'; \"$0\" simulate --policy \"$1\" --device \"$2\" --duration 1 --push $p --out vw > /dev/null || exit 1; \"$0\" simulate --policy \"$1\" --duration 1 --push $p --out vw0 > /dev/null || exit 1; python3 \"$3\" \"$4\" vw 0.1 0.52 ../vw0/motion_bodies.js"
  ${EXO} ${PROJECT_SOURCE_DIR}/trained/walk ${PROJECT_SOURCE_DIR}/trained/recovery-imu+encoder-sagittal
  ${CMAKE_CURRENT_SOURCE_DIR}/check_viewer_chromium.py ${EXOGUARD_CHROMIUM})
set_tests_properties(cli_viewer_headless_chromium PROPERTIES LABELS integration SKIP_RETURN_CODE 77 TIMEOUT 300)
# Every CLI test runs in a directory of its own: they write scratch files with common names
# (e.txt, out.json) and ctest -j2 runs them side by side, so a shared directory is a race
# (CI saw cli_simulate_start_phase read another test's e.txt). Keep this block last, so that it
# reaches every test above.
get_property(cli_tests DIRECTORY PROPERTY TESTS)
foreach(cli_test IN LISTS cli_tests)
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/work/${cli_test})
  set_tests_properties(${cli_test} PROPERTIES WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/work/${cli_test})
endforeach()
# Bad flags are refused before any work with exit 2 and a message naming them: an --out that is a
# file or cannot be created (nothing is left behind), region options of validate, evaluate's
# --seed/--after/--warmup, a push direction out of range or a push after the end of the run.
add_test(NAME cli_bad_flags_exit_2_before_work
  COMMAND sh -c "rm -rf bf; mkdir bf; touch bf/file; t() { \"$0\" \"$@\" > /dev/null 2> bf/e.txt; rc=$?; if test $rc -ne 2; then echo \"$* exited $rc, expected 2\"; cat bf/e.txt; exit 1; fi; }; t stability --directions 3 --out bf/file; grep -q 'bf/file: exists and is not a directory' bf/e.txt || exit 1; t simulate --duration 0.1 --out /proc/exoguard/x; grep -q 'cannot be created' bf/e.txt || exit 1; test ! -e /proc/exoguard || exit 1; t validate --stability-resolution -10 --out bf/v; grep -q -- '--stability-resolution = -10' bf/e.txt && test ! -e bf/v || exit 1; t validate --stability-directions 0 --out bf/v; grep -q -- '--stability-directions = 0' bf/e.txt || exit 1; t stability --directions 0; grep -q -- '--directions = 0: expected 3..3600' bf/e.txt || exit 1; t stability --ladder-step 5; grep -q -- '--ladder-step = 5 N' bf/e.txt || exit 1; printf '[training]\\ntotal_samples = 100\\n[env]\\n[foo]\\n' > bf/foo.toml; t train walk --config bf/foo.toml --out bf/t; grep -q \"unknown key 'foo'; known keys: \\[training\\], \\[ppo\\], \\[optimizer\\], \\[network\\], \\[normalizer\\], \\[env\\], \\[curriculum\\], \\[schedule\\]\" bf/e.txt && test ! -e bf/t || exit 1; t train recovery --sensors imu --actuation sagittal --walk \"$2\" --total-samples -5 --out bf/r; grep -q 'Value -5 not in range 1 to 1000000000000' bf/e.txt && test ! -e bf/r || exit 1; printf 'time,a\\n0,1\\n' > bf/m.csv; t validate --motion bf/m.csv --out bf/vm; test ! -e bf/vm && ! ls -a bf | grep -q '^\\.vm' || { echo 'validate left a report behind'; exit 1; }; t simulate --policy \"$1\" --duration 0.1; grep -q 'a recovery device (it has device.toml), not a walking policy: pass it as --device' bf/e.txt || exit 1; t evaluate walk --pushes 2 --seed -1; grep -q \"'-1': expected an integer >= 0\" bf/e.txt || exit 1; t dataset falls --samples 2 --seed -1 --out bf/falls.csv; grep -q \"'-1': expected an integer >= 0\" bf/e.txt && test ! -e bf/falls.csv || exit 1; t train predictor --sensors imu --data bf/falls.csv --out bf/p --seed -1; grep -q \"'-1': expected an integer >= 0\" bf/e.txt || exit 1; t evaluate walk --pushes 2 --after -5; grep -q 'after = -5' bf/e.txt || exit 1; t evaluate walk --pushes 2 --warmup nan; grep -q 'warmup = nan' bf/e.txt || exit 1; t simulate --push magnitude=100,direction=720,start=1,duration=0.1; grep -q 'direction = 720 deg' bf/e.txt || exit 1; t simulate --duration 2 --push magnitude=100,direction=0,start=5,duration=0.1; grep -q 'before the end of the run' bf/e.txt || exit 1"
  ${EXO} ${PROJECT_SOURCE_DIR}/trained/recovery-imu+encoder-sagittal ${PROJECT_SOURCE_DIR}/tests/data/interim_walker)
set_tests_properties(cli_bad_flags_exit_2_before_work PROPERTIES LABELS unit TIMEOUT 120)
# A number that is not finite is bad input wherever it is read: a NaN in a model file (exoguard
# model exits 2 naming file, line and field) and a NaN feature in a fall data set (train predictor
# exits 2 naming the line and column, and writes no predictor).
add_test(NAME cli_non_finite_numbers_exit_2
  COMMAND sh -c "set -e; rm -rf nf; mkdir nf; sed '0,/^com_m = \\[[^]]*\\]/s//com_m = [nan, 0.1, 0.0]/' \"$1\" > nf/human.toml; grep -q '^com_m = \\[nan' nf/human.toml; set +e; \"$0\" model --model nf/human.toml > /dev/null 2> nf/e.txt; rc=$?; set -e; test $rc -eq 2; grep -q 'human.toml:[0-9]*: body\\[0\\] com_m: nan' nf/e.txt; \"$0\" dataset falls --samples 4 --observations-per-push 2 --policy standing --push-onset 0.1 0.2 --horizon 0.4 --observe-window 0.2 --quiet --out nf/falls.csv > /dev/null; awk -F, 'BEGIN{OFS=\",\"} !/^#/ && !/^sample/ && !done {$12=\"nan\"; done=1} {print}' nf/falls.csv > nf/bad.csv; grep -q ',nan,' nf/bad.csv; set +e; \"$0\" train predictor --sensors imu --data nf/bad.csv --out nf/p > /dev/null 2> nf/e2.txt; rc=$?; set -e; test $rc -eq 2; grep -q \"'nan': expected a finite number\" nf/e2.txt; test ! -e nf/p"
  ${EXO} ${PROJECT_SOURCE_DIR}/model/data/kima_human.toml)
set_tests_properties(cli_non_finite_numbers_exit_2 PROPERTIES LABELS unit TIMEOUT 120)
# Damaged deployed files and configs are bad input, not defaults: an empty device.toml, a device's
# model.svm cut short (libsvm alone reads it), an empty or truncated training config; each exits 2
# naming the file and writes nothing.
add_test(NAME cli_damaged_files_exit_2
  COMMAND sh -c "set -e; rm -rf df; mkdir df; cp -r \"$1\" df/dev; : > df/dev/device.toml; set +e; \"$0\" simulate --device df/dev --duration 0.1 > /dev/null 2> df/e1.txt; rc=$?; set -e; test $rc -eq 2; grep -q 'device.toml: \\[env\\] sensors is missing' df/e1.txt; cp -r \"$1\" df/dev2; head -n 200 \"$1/predictor/model.svm\" > df/dev2/predictor/model.svm; set +e; \"$0\" simulate --device df/dev2 --duration 0.1 > /dev/null 2> df/e2.txt; rc=$?; set -e; test $rc -eq 2; grep -q 'support vector lines' df/e2.txt; : > df/empty.toml; set +e; \"$0\" train walk --config df/empty.toml --out df/run 2> df/e3.txt; rc=$?; set -e; test $rc -eq 2; grep -q 'total_samples is missing' df/e3.txt; test ! -e df/run; head -n 3 \"$2\" > df/cut.toml; set +e; \"$0\" train walk --config df/cut.toml --out df/run 2> df/e4.txt; rc=$?; set -e; test $rc -eq 2; test ! -e df/run"
  ${EXO} ${PROJECT_SOURCE_DIR}/trained/recovery-imu-sagittal ${CMAKE_CURRENT_SOURCE_DIR}/data/walk_tiny.toml)
set_tests_properties(cli_damaged_files_exit_2 PROPERTIES LABELS unit TIMEOUT 120)
# simulate --out writes its three files into a temporary folder and moves them in only when all are
# whole: a run too short for its gait trial exits 2 naming --duration and leaves no --out behind.
add_test(NAME cli_simulate_out_whole_or_nothing
  COMMAND sh -c "rm -rf sd; \"$0\" simulate --duration 0.002 --out sd 2> sd_e.txt; rc=$?; test $rc -eq 2 && grep -q -- '--duration = 0.002 s' sd_e.txt && test ! -e sd && test -z \"$(ls -a | grep '^\\.sd\\.')\" && \"$0\" simulate --duration 0.1 --out sd > /dev/null && test -s sd/motion.mot && test -s sd/trajectory.csv && test -s sd/gait_trial.csv"
  ${EXO})
set_tests_properties(cli_simulate_out_whole_or_nothing PROPERTIES LABELS unit TIMEOUT 60)
# A diverging simulation is reported with its own exit status (4), its time and reason, not as a
# fall or an internal error: the explicit step at 2 ms blows up within 10 ms.
add_test(NAME cli_simulate_divergence_exits_4
  COMMAND sh -c "\"$0\" simulate --substep 0.002 --duration 1 > d.txt 2> de.txt; rc=$?; test $rc -eq 4 || { cat d.txt de.txt; echo \"exit $rc, expected 4\"; exit 1; }; grep -q 'the simulation diverged at' d.txt && grep -q 'generalized speed' de.txt && ! grep -q 'did not fall' d.txt || { cat d.txt de.txt; exit 1; }; \"$0\" simulate --substep 0.002 --duration 1 --json > d.json; test $? -eq 4 && python3 -c \"import json; j=json.load(open('d.json')); assert j['diverged'] and not j['fell'] and 'blew up' in j['divergence'], j\""
  ${EXO})
set_tests_properties(cli_simulate_divergence_exits_4 PROPERTIES LABELS unit)
# validate under mpirun spreads its stability regions over the ranks: -np 2 gives the metrics of
# one process, number for number (wall times aside), and only rank 0 writes the report.
add_test(NAME cli_validate_mpi_ranks_give_one_process_report
  COMMAND sh -c "rm -rf v1 v2; a='--suite stability --stability-directions 3 --stability-resolution 200 --stability-settle 1 --stability-onsets 1 --no-figures --quiet'; \"$1\" validate $a --out v1 > v1.txt 2>&1; test $? -le 1 || { cat v1.txt; exit 1; }; \"$0\" --allow-run-as-root --oversubscribe -n 2 \"$1\" validate $a --out v2 > v2.txt 2>&1; grep -q 'report v2/index.html' v2.txt || { cat v2.txt; exit 1; }; test $(grep -c 'report v2/index.html' v2.txt) -eq 1 || { echo 'printed by more than one rank'; exit 1; }; python3 \"$2\" v1/metrics.json v2/metrics.json"
  ${MPIEXEC_EXECUTABLE} ${EXO} ${CMAKE_CURRENT_SOURCE_DIR}/compare_metrics.py)
set_tests_properties(cli_validate_mpi_ranks_give_one_process_report PROPERTIES LABELS integration TIMEOUT 600)
# evaluate walk --device: the gate's switch-off after survived pushes (off again within 3 s of the push's end)
# and its false switch-ons per minute of unpushed walking, counted consistently; --after under 3 s says why
# the switch-off is not measured, and a negative --unpushed-seconds exits 2.
add_test(NAME cli_evaluate_walk_device_gate
  COMMAND sh -c "set -e; \"$0\" evaluate walk --policy \"$1\" --device \"$2\" --pushes 4 --unpushed-seconds 20 --quiet --json > g.json; python3 -c 'import json,sys; d=json.load(open(sys.argv[1]))[\"with_device\"]; g=d[\"gate_off_again\"]; u=d[\"unpushed\"]; assert g[\"within_s_of_push_end\"] == 3.0; assert 0 <= g[\"of_those_off_again\"] <= g[\"survived_with_device_switched_on\"] <= d[\"trials_device_switched_on\"] <= 4, g; assert g[\"saved_switched_on\"] <= len(d[\"saved_by_device\"]); n=g[\"survived_with_device_switched_on\"]; assert g[\"share_off_again\"] == (g[\"of_those_off_again\"] / n if n else None); assert u[\"walks\"] == 1 and u[\"walk_s\"] == 20.0 and 0 < u[\"watched_s\"] <= 19.5, u; assert abs(u[\"false_switch_ons_per_minute\"] - 60.0 * u[\"switch_ons\"] / u[\"watched_s\"]) < 1e-12' g.json; \"$0\" evaluate walk --policy \"$1\" --device \"$2\" --pushes 1 --after 1 --unpushed-seconds 0 --quiet --json > h.json; grep -q 'not measured: --after = 1 s' h.json; ! grep -q '\"unpushed\"' h.json; if \"$0\" evaluate walk --policy \"$1\" --device \"$2\" --unpushed-seconds -1 2> e.txt; then exit 1; else test $? -eq 2; fi; grep -q 'unpushed-seconds' e.txt"
  ${EXO} ${PROJECT_SOURCE_DIR}/trained/walk ${PROJECT_SOURCE_DIR}/trained/recovery-imu+encoder-sagittal)
set_tests_properties(cli_evaluate_walk_device_gate PROPERTIES LABELS unit)
# dataset falls --push-dv (and --exo none, recorded twice in the header): pushes by velocity change near a walker's boundary; every magnitude is dv x mass /
# duration within the range, the header records the velocity changes and the mass; a reversed range exits 2.
add_test(NAME cli_dataset_falls_push_dv
  COMMAND sh -c "set -e; rm -f dv.csv; \"$0\" dataset falls --policy \"$1\" --samples 8 --observations-per-push 2 --push-onset 0.3 0.6 --push-dv 0.4 1.0 --push-duration 0.04 --horizon 0.5 --observe-window 0.3 --exo none --out dv.csv --quiet > dv.txt; test $(grep -o 'exo.:.none' dv.csv | wc -l) -eq 2; python3 -c 'import json,sys,csv; lines=open(sys.argv[1]).read().splitlines(); hdr=[l for l in lines if l.startswith(\"#\")]; blob=\" \".join(hdr); i=blob.index(\"velocity_change_mps\"); assert \"[0.4,1.0]\" in blob[i:i+80], blob[i:i+80]; m=float(blob[i:].split(\"pushed_mass_kg\\\":\")[1].split(\",\")[0].split(\"}\")[0]); rows=list(csv.DictReader([l for l in lines if not l.startswith(\"#\")])); assert len(rows) == 8; lo, hi = 0.4*m/0.04, 1.0*m/0.04; assert all(lo - 1e-6 <= float(r[\"push_magnitude_N\"]) <= hi + 1e-6 for r in rows), [r[\"push_magnitude_N\"] for r in rows]; assert all(float(r[\"push_duration_s\"]) == 0.04 for r in rows)' dv.csv; if \"$0\" dataset falls --policy \"$1\" --samples 2 --push-dv 1.0 0.4 --out bad.csv 2> e.txt; then exit 1; else test $? -eq 2; fi; grep -q 'push-dv 1 0.4' e.txt; test ! -e bad.csv"
  ${EXO} ${PROJECT_SOURCE_DIR}/tests/data/interim_walker)
set_tests_properties(cli_dataset_falls_push_dv PROPERTIES LABELS unit)
# evaluate predictor online: each alarm persistence's recall is its warned share of the pushed falls, and the
# operating point is the shortest persistence with at most one false alarm per minute (or says there is none).
add_test(NAME cli_evaluate_predictor_operating_point
  COMMAND sh -c "set -e; rm -rf d.csv pred; \"$0\" dataset falls --policy \"$1\" --samples 80 --push-dv 0.4 1.0 --push-duration 0.04 --out d.csv --quiet > /dev/null; \"$0\" train predictor --sensors imu+encoder --data d.csv --out pred --folds 3 --C 10 --gamma 0.1 > /dev/null; \"$0\" evaluate predictor pred --folds 3 --trials 6 --walk-seconds 20 --json > ev.json; python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); rows=d[\"by_alarm_persistence\"]; f=d[\"pushed_falls\"]; assert all(r[\"recall\"] == (r[\"falls_warned\"] / f if f else None) for r in rows), rows; op=d[\"at_most_one_false_alarm_per_minute\"]; ok=[r for r in rows if r[\"false_alarms_per_minute\"] is not None and r[\"false_alarms_per_minute\"] <= 1.0]; assert (op[\"persistence_ms\"] == ok[0][\"persistence_ms\"] and op[\"recall\"] == ok[0][\"recall\"]) if ok else (\"note\" in op and \"persistence_ms\" not in op), (op, rows)' ev.json"
  ${EXO} ${PROJECT_SOURCE_DIR}/trained/walk)
set_tests_properties(cli_evaluate_predictor_operating_point PROPERTIES LABELS unit)
# The bad-input table: every row exits 2, names its phrase and writes nothing (tests/cli/bad_inputs.tsv).
add_test(NAME cli_bad_input_table
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/bad_input_table.sh ${EXO} ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs.tsv
          ${PROJECT_SOURCE_DIR}/trained/walk ${PROJECT_SOURCE_DIR}/trained/recovery-imu+encoder-sagittal
          ${PROJECT_SOURCE_DIR}/configs/walk_v4.toml)
set_tests_properties(cli_bad_input_table PROPERTIES LABELS unit)

# A predictor learned on the gait with another exo (here none) is allowed but said, and recorded.
add_test(NAME cli_train_recovery_warns_of_the_predictors_exo
  COMMAND sh -c "rm -rf rec_px; \"$0\" train recovery --sensors imu --actuation sagittal --walk \"$2\" --predictor \"$3\" --config \"$1\" --out rec_px > px.txt 2>&1 || { cat px.txt; exit 1; }; grep -q 'warning: --predictor .* wearing no exo; this device.s exo is sagittal' px.txt && grep -q '\"fall_predictor_data_exo\": \"none\"' rec_px/metadata.json"
  ${EXO} ${CMAKE_CURRENT_SOURCE_DIR}/data/recovery_tiny.toml ${PROJECT_SOURCE_DIR}/tests/data/interim_walker
  ${PROJECT_SOURCE_DIR}/tests/data/tiny_predictor)
set_tests_properties(cli_train_recovery_warns_of_the_predictors_exo PROPERTIES LABELS unit TIMEOUT 300)
