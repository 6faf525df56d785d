# the `slurm` test: data/slurm/nightly.sbatch on a real one-node Slurm cluster of the test's own
# (data/slurm/local-cluster/); skipped (exit 77) when not root or without the Slurm packages, which
# scripts/setup installs with HOPBENCH_TEST_PACKAGES=1 (so CI runs it). About a minute.
add_test(NAME "slurm: nightly.sbatch on a one-node cluster merges, compares and resumes a requeued shard"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh $<TARGET_FILE:hopbench> ${CMAKE_SOURCE_DIR})
set_tests_properties("slurm: nightly.sbatch on a one-node cluster merges, compares and resumes a requeued shard"
                     PROPERTIES LABELS slurm TIMEOUT 300 SKIP_RETURN_CODE 77)
