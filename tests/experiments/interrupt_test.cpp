// DeferInterrupts: a signal arriving inside the scope waits until the scope's work is done, then
// ends the process as the default action would; outside any scope the default applies.
#include "experiments/interrupt.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <csignal>
#include <cstdio>

#include "tests/support/pdrbench_exe.hpp"

namespace {
/// Forks; the child raises `sig` inside a DeferInterrupts scope, then writes `file`; returns
/// the child's wait status.
int child_status(int sig, const std::string& file) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::signal(sig, SIG_DFL);  // as in pdrbench; the test runner's own handler is inherited otherwise
    {
      pdr::experiments::DeferInterrupts hold;
      ::kill(::getpid(), sig);  // delivered now, held by the scope
      if (std::FILE* f = std::fopen(file.c_str(), "w")) {
        std::fputs("complete\n", f);
        std::fclose(f);
      }
    }
    ::_exit(0);  // not reached: the held signal ends the process when the scope closes
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return status;
}
}  // namespace

TEST_CASE("a signal inside DeferInterrupts ends the process only after the scope's work", "[interrupt]") {
  for (int sig : {SIGINT, SIGTERM}) {
    pdr::test::TempDir d;
    const auto file = d.file("out.txt");
    const int status = child_status(sig, file);
    CHECK(WIFSIGNALED(status));
    CHECK(WTERMSIG(status) == sig);
    CHECK(pdr::test::slurp(file) == "complete\n");
  }
}

TEST_CASE("DeferInterrupts restores the previous handlers", "[interrupt]") {
  struct sigaction before {
  }, after{};
  ::sigaction(SIGINT, nullptr, &before);
  { pdr::experiments::DeferInterrupts hold; }
  ::sigaction(SIGINT, nullptr, &after);
  CHECK(after.sa_handler == before.sa_handler);
}
