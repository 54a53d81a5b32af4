# The program: bad input exits 2 and writes nothing; the main commands run.
set(EXO $<TARGET_FILE:exoguard>)
add_test(NAME cli_bad_input_exits_2
  COMMAND sh -c "rm -rf cli_bad_out; \"$0\" simulate --push magnitude=800,direction=0,start=0.5,duration=-1 --out cli_bad_out 2>err.txt; rc=$?; grep -q 'duration = -1 s' err.txt && test $rc -eq 2 && test ! -e cli_bad_out && \"$0\" simulate --no-such-flag; test $? -eq 2 && \"$0\" model --exo elbow; test $? -eq 2" ${EXO})
add_test(NAME cli_model_json COMMAND sh -c "\"$0\" model --exo sagittal --json | grep -q '\"constraint_equations\": 8'" ${EXO})
add_test(NAME cli_simulate_writes_motion
  COMMAND sh -c "rm -rf cli_sim_out; \"$0\" simulate --duration 0.5 --out cli_sim_out --json > sim.json && grep -q endheader cli_sim_out/motion.mot && head -1 cli_sim_out/trajectory.csv | grep -q hip_flexion_l_rad && grep -q '\"fell\"' sim.json" ${EXO})
set_tests_properties(cli_bad_input_exits_2 cli_model_json cli_simulate_writes_motion PROPERTIES LABELS unit)
add_test(NAME cli_evaluate_missing_policy_exits_2
  COMMAND sh -c "\"$0\" evaluate walk --policy /nonexistent/policy --pushes 3 2>err2.txt; rc=$?; grep -q '/nonexistent/policy' err2.txt && test $rc -eq 2" ${EXO})
set_tests_properties(cli_evaluate_missing_policy_exits_2 PROPERTIES LABELS unit)
# Training under mpirun with 2 ranks: a link order that lets a stub MPI_Init (Debian's ipopt.pc
# brings the sequential MUMPS in) shadow Open MPI's aborts here before the first iteration.
add_test(NAME cli_train_walk_2ranks
  COMMAND sh -c "rm -rf cli_train_out; \"$0\" --allow-run-as-root --oversubscribe -n 2 \"$1\" train walk --config \"$2\" --out cli_train_out > train.txt 2>&1 || { cat train.txt; exit 1; }; test -s cli_train_out/policy.exgp && grep -q '\"ranks\": 2' cli_train_out/metadata.json && test $(wc -l < cli_train_out/curriculum.csv) -eq 5 && tail -1 cli_train_out/curriculum.csv | grep -q '^4,0,'"
  ${MPIEXEC_EXECUTABLE} ${EXO} ${CMAKE_CURRENT_SOURCE_DIR}/data/walk_tiny.toml)
set_tests_properties(cli_train_walk_2ranks PROPERTIES LABELS unit TIMEOUT 300)
