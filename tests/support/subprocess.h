#pragma once
// Runs a child process for the integration tests (fork + execv, output captured to files).

#include <sys/types.h>

#include <string>
#include <vector>

namespace liftsim::testing {

struct ProcessResult {
  int exit_code = -1;  // -1: killed by a signal or timed out
  bool timed_out = false;
  std::string out;
  std::string err;
};

class ChildProcess {
 public:
  // Starts argv[0] with arguments argv[1..]; stdout and stderr go to temporary files.
  explicit ChildProcess(const std::vector<std::string>& argv);
  ~ChildProcess();  // kills the child if it still runs
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  // True once the child has exited (does not block).
  bool Exited();
  // Waits for the child; after timeout_s it is killed (SIGKILL) and timed_out is set.
  ProcessResult Wait(double timeout_s);
  void Signal(int signal);
  pid_t pid() const { return pid_; }

 private:
  pid_t pid_ = -1;
  std::string out_path_;
  std::string err_path_;
  bool waited_ = false;
  int status_ = 0;
};

inline ProcessResult RunProcess(const std::vector<std::string>& argv, double timeout_s = 120.0) {
  ChildProcess p(argv);
  return p.Wait(timeout_s);
}

std::string ReadFile(const std::string& path);

// A UDP port on 127.0.0.1 that was free a moment ago.
int FreeUdpPort();

// A DDS domain id unlikely to collide with other tests running in parallel.
int TestDomainId();

}  // namespace liftsim::testing
