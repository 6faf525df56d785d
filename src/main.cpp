// main.cpp: placeholder until the CLI lands.
#include <cstdio>
#include "version.h"
int main() { std::printf("hopbench %s\n", HOPBENCH_VERSION); }
