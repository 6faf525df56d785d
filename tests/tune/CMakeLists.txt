# tests of src/tune/: the search on synthetic objectives (optimizer_test.cpp, cmaes_test.cpp), and `hopbench tune`
# end to end on a tiny tune: bad input, threads, a kill and its resume (tune_cli_test.sh), a foot's own
# mechanical keys (tune_design_test.sh), the tie-break of evaluations sharing the best (tune_tiebreak_test.sh),
# the pick among several tunes (tune_pooled_test.sh)
hopbench_test(tune_test SEES tune SOURCES optimizer_test.cpp cmaes_test.cpp LIBS hoptune)
add_test(NAME "tune: bad input exits 2, threads give the same tune.csv, a killed tune resumes to the same result"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tune_cli_test.sh ${CMAKE_BINARY_DIR}/hopbench
                 ${CMAKE_BINARY_DIR}/tune-cli-test)
set_tests_properties("tune: bad input exits 2, threads give the same tune.csv, a killed tune resumes to the same result"
                     PROPERTIES LABELS "cli;kill" TIMEOUT 300)
add_test(NAME "tune: cmaes rounds give the same tune.csv at any thread count and resume after a kill; the folder is locked"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tune_rounds_test.sh ${CMAKE_BINARY_DIR}/hopbench
                 ${CMAKE_BINARY_DIR}/tune-rounds-test)
set_tests_properties("tune: cmaes rounds give the same tune.csv at any thread count and resume after a kill; the folder is locked"
                     PROPERTIES LABELS "cli;kill" TIMEOUT 300)
# data/scenarios/feet-design-tuned.toml at a tiny size: each foot's own mechanical keys tuned and applied; and
# feet-margin-tuned.toml's terrains spread over its difficulty levels
add_test(NAME "tune: the mechanism scenario tunes each foot's own feet keys, runs them, and keeps the best's"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tune_design_test.sh ${CMAKE_BINARY_DIR}/hopbench ${CMAKE_SOURCE_DIR}
                 ${CMAKE_BINARY_DIR}/tune-design-test)
set_tests_properties("tune: the mechanism scenario tunes each foot's own feet keys, runs them, and keeps the best's"
                     PROPERTIES LABELS cli TIMEOUT 300)
# several evaluations crossing every training terrain: the tie-break runs them again and keeps the best there
add_test(NAME "tune: evaluations sharing the best run again on the tie-break terrains, the best there kept, at any thread count and after a kill"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tune_tiebreak_test.sh ${CMAKE_BINARY_DIR}/hopbench ${CMAKE_SOURCE_DIR}
                 ${CMAKE_BINARY_DIR}/tune-tiebreak-test)
set_tests_properties("tune: evaluations sharing the best run again on the tie-break terrains, the best there kept, at any thread count and after a kill"
                     PROPERTIES LABELS "cli;kill" TIMEOUT 300)
# scripts/feet_pooled.py over a simplex and a CMA-ES tune: the tune's objective, each foot's pick among
# every tune's values on terrains of a third seed, the refusals
add_test(NAME "tune: feet_pooled.py keeps for each foot the least objective among several tunes' values, on a third seed"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tune_pooled_test.sh ${CMAKE_BINARY_DIR}/hopbench ${CMAKE_SOURCE_DIR}
                 ${CMAKE_BINARY_DIR}/tune-pooled-test)
set_tests_properties("tune: feet_pooled.py keeps for each foot the least objective among several tunes' values, on a third seed"
                     PROPERTIES LABELS cli TIMEOUT 300)
# a Slurm array of one tune per foot on the one-node cluster of data/slurm/local-cluster (label slurm)
add_test(NAME "tune: a Slurm array of one tune per foot gives each foot's rows of the one-process tune"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tune_slurm_test.sh $<TARGET_FILE:hopbench> ${CMAKE_SOURCE_DIR})
set_tests_properties("tune: a Slurm array of one tune per foot gives each foot's rows of the one-process tune"
                     PROPERTIES LABELS slurm TIMEOUT 300 SKIP_RETURN_CODE 77)
