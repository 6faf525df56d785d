# tests of src/batch/ and src/app/: the batch runner and the command line (runs build/hopbench)
hopbench_test(batch_test SOURCES batch_test.cpp adaptive_test.cpp terrain_files_test.cpp strobes_test.cpp levels_test.cpp input_test.cpp shard_test.cpp LIBS hopbatch)
add_dependencies(batch_test hopbench)
