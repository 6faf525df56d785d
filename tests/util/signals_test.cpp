// Tests of src/util/signals.h: a stop signal held over a scope arrives when it ends.
#include <catch2/catch.hpp>

#include <signal.h>

#include "util/signals.h"

namespace {

volatile sig_atomic_t g_seen = 0;
extern "C" void note_signal(int sig) { g_seen = sig; }

}  // namespace

TEST_CASE("signals: a stop signal raised while held is delivered when the scope ends, not before", "[util]") {
  for (int sig : {SIGTERM, SIGINT, SIGHUP}) {
    INFO(sig);
    struct sigaction on {}, old {};
    on.sa_handler = note_signal;
    sigemptyset(&on.sa_mask);
    REQUIRE(sigaction(sig, &on, &old) == 0);
    g_seen = 0;
    {
      const hop::StopSignalsHeld held;
      raise(sig);
      CHECK(g_seen == 0);  // held
    }
    CHECK(g_seen == sig);  // delivered at the end of the scope
    // and not held any longer
    g_seen = 0;
    raise(sig);
    CHECK(g_seen == sig);
    sigaction(sig, &old, nullptr);
  }
}
