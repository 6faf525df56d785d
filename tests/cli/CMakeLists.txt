# tests of src/app/ and the commands it drives, through build/hopbench: the flags run,
# terrain and replay share, what messages suggest, replay's batch run against a new run, the trace
# and its documented columns, partial reports, `chaos` on a user's series, and `subsets`. Label `cli`.
hopbench_test(cli_test SEES app
  SOURCES shared_flags_test.cpp messages_test.cpp replay_test.cpp report_test.cpp chaos_test.cpp input_values_test.cpp
          subsets_test.cpp
  LIBS hopbatch
  LABELS cli)
add_dependencies(cli_test hopbench)
