#pragma once
// Starts, watches, restarts and stops the processes of a launch file. Restarts back off (the delay
// doubles after each run shorter than kStableRun_s, up to kMaxRestartDelay_s), stop after restart_limit
// such quick failures in a row (a process that cannot stay up is reported, not retried forever), and
// never follow exit code 2, the stack's "refused its command line or configuration": restarting would
// fail the same way. Non-blocking:
// poll() reaps exits, applies the restart policy and escalates a stop from SIGINT to SIGTERM to SIGKILL, so the
// launcher's loop keeps answering requests while a process winds down.
// Each child's stdout and stderr come back through pipes: poll() copies them line by line to the
// launcher's own stdout and stderr and hands every line (and the launcher's own "[launch]" lines) to the
// output callback, which walk_launch publishes on walk/log.
#include <sys/types.h>

#include <chrono>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "walk_tools/launch_file.hpp"
#include "walk_tools/output_lines.hpp"

namespace walk::tools {

class ProcessSupervisor {
 public:
  using Clock = std::chrono::steady_clock;

  // process = the launch file's name, or "launch" for the launcher's own lines.
  using OnOutputLine = std::function<void(const std::string& process, const std::string& line)>;

  ProcessSupervisor(std::vector<ProcessSpec> specs, double sigint_timeout_s, double sigterm_timeout_s,
                    OnOutputLine on_output_line = {});
  ~ProcessSupervisor();  // stops everything still running, blocking

  void start_autostart();
  // "" on success, else why not (unknown name, already running). A process still exiting after stop()
  // starts again as soon as it has exited.
  std::string start(const std::string& name);
  std::string stop(const std::string& name);
  // start() was asked while the process was still exiting from a stop: it starts once it has exited.
  bool start_pending(const std::string& name) const;
  void stop_all();
  // A launcher line ("[launch] ..."): to stderr and, as process "launch", to the output callback.
  void report(const std::string& line);
  void poll();
  bool all_stopped() const;
  // A required process exited and will not be restarted (the end of the run), and its exit code.
  bool required_exited() const { return required_exited_; }
  int required_exit_code() const { return required_exit_code_; }

  struct Status {
    std::string name;
    bool running = false;
    pid_t pid = 0;
    unsigned restarts = 0;
    int last_exit_code = 0;  // 128 + signal when killed by one
  };
  std::vector<Status> status() const;

 private:
  enum class Stage { kStopped, kRunning, kSigint, kSigterm, kSigkill, kRestartPending };
  // One of a child's output pipes (read end, non-blocking) and the launcher stream it is copied to.
  struct OutputPipe {
    int fd = -1;
    std::FILE* copy_to = nullptr;
    LineSplitter lines;
  };
  struct Managed {
    ProcessSpec spec;
    Stage stage = Stage::kStopped;
    pid_t pid = 0;
    unsigned restarts = 0;
    unsigned quick_failures = 0;  // runs shorter than kStableRun_s in a row
    int last_exit_code = 0;
    bool stop_requested = false;
    bool start_after_exit = false;  // started while its stop was under way: spawn again on exit
    Clock::time_point deadline;
    Clock::time_point started;
    double next_delay_s = 0.0;  // the restart back-off: restart_delay_s, doubled per quick failure
    OutputPipe out;
    OutputPipe err;
  };
  static constexpr double kStableRun_s = 10.0;
  static constexpr double kMaxRestartDelay_s = 8.0;
  static constexpr double kMinBackOff_s = 0.1;
  static constexpr int kConfigurationError = 2;
  Managed* find(const std::string& name);
  void spawn(Managed& process);
  void on_exit(Managed& process, int wait_status);
  void escalate(Managed& process, Clock::time_point now);
  void pump(const std::string& name, OutputPipe& pipe, bool until_closed);
  void close_pipe(const std::string& name, OutputPipe& pipe);
  void emit(const std::string& name, const OutputPipe& pipe, const std::string& line);

  std::vector<Managed> processes_;
  double sigint_timeout_s_;
  double sigterm_timeout_s_;
  OnOutputLine on_output_line_;
  bool required_exited_ = false;
  int required_exit_code_ = 0;
};

}  // namespace walk::tools
