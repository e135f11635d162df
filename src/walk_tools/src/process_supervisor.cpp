#include "walk_tools/process_supervisor.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdarg>
#include <cstdio>
#include <thread>

namespace walk::tools {
namespace {

ProcessSupervisor::Clock::duration seconds(double s) {
  return std::chrono::duration_cast<ProcessSupervisor::Clock::duration>(std::chrono::duration<double>(s));
}

std::string formatted(const char* format, ...) __attribute__((format(printf, 1, 2)));
std::string formatted(const char* format, ...) {
  char text[512];
  va_list args;
  va_start(args, format);
  std::vsnprintf(text, sizeof text, format, args);
  va_end(args);
  return text;
}

}  // namespace

ProcessSupervisor::ProcessSupervisor(std::vector<ProcessSpec> specs, double sigint_timeout_s, double sigterm_timeout_s,
                                     OnOutputLine on_output_line)
    : sigint_timeout_s_(sigint_timeout_s),
      sigterm_timeout_s_(sigterm_timeout_s),
      on_output_line_(std::move(on_output_line)) {
  for (auto& spec : specs) {
    Managed process;
    process.spec = std::move(spec);
    processes_.push_back(std::move(process));
  }
}

ProcessSupervisor::~ProcessSupervisor() {
  stop_all();
  while (!all_stopped()) {
    poll();
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

ProcessSupervisor::Managed* ProcessSupervisor::find(const std::string& name) {
  for (auto& process : processes_) {
    if (process.spec.name == name) return &process;
  }
  return nullptr;
}

void ProcessSupervisor::start_autostart() {
  for (auto& process : processes_) {
    if (process.spec.autostart) spawn(process);
  }
}

std::string ProcessSupervisor::start(const std::string& name) {
  Managed* process = find(name);
  if (process == nullptr) return "no process named '" + name + "' in the launch file";
  const bool stopping = process->stop_requested && process->pid != 0;
  if (!stopping && process->stage != Stage::kStopped && process->stage != Stage::kRestartPending)
    return name + " is already running";
  process->quick_failures = 0;  // the operator's start: the restart limit counts afresh
  if (stopping) {
    process->start_after_exit = true;  // a `stop` then `start`: it starts again as soon as it has exited
    return "";
  }
  spawn(*process);
  return "";
}

bool ProcessSupervisor::start_pending(const std::string& name) const {
  for (const auto& process : processes_) {
    if (process.spec.name == name) return process.start_after_exit;
  }
  return false;
}

std::string ProcessSupervisor::stop(const std::string& name) {
  Managed* process = find(name);
  if (process == nullptr) return "no process named '" + name + "' in the launch file";
  process->stop_requested = true;
  process->start_after_exit = false;
  if (process->stage == Stage::kRestartPending) process->stage = Stage::kStopped;
  if (process->stage != Stage::kRunning) return process->stage == Stage::kStopped ? name + " is not running" : "";
  kill(process->pid, SIGINT);
  process->stage = Stage::kSigint;
  process->deadline = Clock::now() + seconds(sigint_timeout_s_);
  return "";
}

void ProcessSupervisor::stop_all() {
  for (auto& process : processes_) stop(process.spec.name);
}

void ProcessSupervisor::spawn(Managed& process) {
  const auto args = command_line(process.spec);
  // Built before fork: the child of a threaded process should only exec.
  const auto environment = child_environment(process.spec, environ);
  std::vector<char*> envp;
  envp.reserve(environment.size() + 1);
  for (const auto& entry : environment) envp.push_back(const_cast<char*>(entry.c_str()));
  envp.push_back(nullptr);
  int out[2] = {-1, -1}, err[2] = {-1, -1};
  if (pipe2(out, O_CLOEXEC) != 0 || pipe2(err, O_CLOEXEC) != 0) {
    report("[launch] cannot create output pipes for " + process.spec.name + ": its output goes straight through");
  }
  const pid_t pid = fork();
  if (pid < 0) {
    for (int fd : {out[0], out[1], err[0], err[1]})
      if (fd >= 0) close(fd);
    report("[launch] cannot start " + process.spec.name + ": fork failed");
    process.stage = Stage::kStopped;
    return;
  }
  if (pid == 0) {
    // The launcher must never stall or end a control loop: a full pipe loses the line instead of
    // blocking the child's write (non-blocking), and a launcher that died does not kill it (SIGPIPE
    // ignored, which exec keeps).
    for (int fd : {out[1], err[1]})
      if (fd >= 0) fcntl(fd, F_SETFL, fcntl(fd, F_GETFL) | O_NONBLOCK);
    signal(SIGPIPE, SIG_IGN);
    if (out[1] >= 0) dup2(out[1], STDOUT_FILENO);
    if (err[1] >= 0) dup2(err[1], STDERR_FILENO);
    setpgid(0, 0);  // its own group: the terminal's Ctrl-C reaches the launcher, which stops it in order
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, nullptr);
    // Nothing of the launcher's survives into the child but stdio: without this every child held the
    // launcher's DDS sockets and shared-memory port locks for its whole life.
    close_range(3, ~0U, 0);
    std::vector<char*> argv;
    argv.reserve(args.size() + 1);
    for (const auto& arg : args) argv.push_back(const_cast<char*>(arg.c_str()));
    argv.push_back(nullptr);
    execvpe(argv[0], argv.data(), envp.data());
    std::fprintf(stderr, "[launch] cannot start %s: executable '%s' not found\n", process.spec.name.c_str(), argv[0]);
    _exit(127);
  }
  for (int fd : {out[1], err[1]})
    if (fd >= 0) close(fd);
  process.out = {out[0], stdout, {}};
  process.err = {err[0], stderr, {}};
  for (int fd : {out[0], err[0]})
    if (fd >= 0) fcntl(fd, F_SETFL, fcntl(fd, F_GETFL) | O_NONBLOCK);
  process.pid = pid;
  process.started = Clock::now();
  process.stage = Stage::kRunning;
  process.stop_requested = false;
  report(formatted("[launch] started %s (pid %d)", process.spec.name.c_str(), pid));
}

void ProcessSupervisor::report(const std::string& line) {
  std::fprintf(stderr, "%s\n", line.c_str());
  if (on_output_line_) on_output_line_("launch", line);
}

void ProcessSupervisor::emit(const std::string& name, const OutputPipe& pipe, const std::string& line) {
  std::fprintf(pipe.copy_to, "%s\n", line.c_str());
  std::fflush(pipe.copy_to);  // in order with the launcher's other stream, and kept if it is killed
  if (on_output_line_) on_output_line_(name, line);
}

// Copies what the pipe holds now (until_closed: until the child's end is closed too) line by line.
void ProcessSupervisor::pump(const std::string& name, OutputPipe& pipe, bool until_closed) {
  if (pipe.fd < 0) return;
  const auto on_line = [&](const std::string& line) { emit(name, pipe, line); };
  char buffer[4096];
  for (int idle = 0; idle < 50;) {
    const ssize_t n = read(pipe.fd, buffer, sizeof buffer);
    if (n > 0) {
      pipe.lines.feed(buffer, static_cast<std::size_t>(n), on_line);
      continue;
    }
    if (n == 0 || (errno != EAGAIN && errno != EINTR)) return close_pipe(name, pipe);
    if (!until_closed) return;
    // The child is gone but a process it started may still hold the pipe: wait a little, then let go.
    ++idle;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  close_pipe(name, pipe);
}

void ProcessSupervisor::close_pipe(const std::string& name, OutputPipe& pipe) {
  pipe.lines.finish([&](const std::string& line) { emit(name, pipe, line); });
  std::fflush(pipe.copy_to);
  close(pipe.fd);
  pipe.fd = -1;
}

void ProcessSupervisor::on_exit(Managed& process, int wait_status) {
  pump(process.spec.name, process.out, true);
  pump(process.spec.name, process.err, true);
  process.last_exit_code = WIFEXITED(wait_status) ? WEXITSTATUS(wait_status) : 128 + WTERMSIG(wait_status);
  report(formatted("[launch] %s exited with code %d", process.spec.name.c_str(), process.last_exit_code));
  process.pid = 0;
  const bool failed = process.last_exit_code != 0;
  const bool misconfigured = process.last_exit_code == kConfigurationError;
  const bool restart =
      !process.stop_requested && !misconfigured &&
      (process.spec.restart == RestartPolicy::kAlways || (process.spec.restart == RestartPolicy::kOnFailure && failed));
  if (misconfigured && !process.stop_requested && process.spec.restart != RestartPolicy::kNever) {
    report(formatted("[launch] %s refused its configuration (exit 2): not restarted", process.spec.name.c_str()));
  }
  const auto now = Clock::now();
  const bool quick = std::chrono::duration<double>(now - process.started).count() < kStableRun_s;
  process.quick_failures = quick && failed ? process.quick_failures + 1 : 0;
  const bool given_up =
      restart && process.spec.restart_limit > 0 && process.quick_failures > process.spec.restart_limit;
  if (given_up) {
    report(
        formatted("[launch] %s failed %u times in a row within %.0f s of its start: not restarted (restart_limit %u)",
                  process.spec.name.c_str(), process.quick_failures, kStableRun_s, process.spec.restart_limit));
  }
  if (restart && !given_up) {
    // Quick failures in a row double the delay (from at least kMinBackOff_s, so a restart_delay_s of 0 backs
    // off too); a run that lasted starts again from restart_delay_s.
    process.next_delay_s = quick && process.restarts > 0
                               ? std::min(std::max(2.0 * process.next_delay_s, kMinBackOff_s),
                                          std::max(kMaxRestartDelay_s, process.spec.restart_delay_s))
                               : process.spec.restart_delay_s;
    process.stage = Stage::kRestartPending;
    process.deadline = now + seconds(process.next_delay_s);
    return;
  }
  if (process.start_after_exit) {
    process.start_after_exit = false;
    spawn(process);
    return;
  }
  process.stage = Stage::kStopped;
  if (process.spec.required && !process.stop_requested) {
    required_exited_ = true;
    required_exit_code_ = process.last_exit_code;
  }
}

void ProcessSupervisor::escalate(Managed& process, Clock::time_point now) {
  if (now < process.deadline) return;
  if (process.stage == Stage::kSigint) {
    report(formatted("[launch] %s ignored SIGINT; sending SIGTERM", process.spec.name.c_str()));
    kill(process.pid, SIGTERM);
    process.stage = Stage::kSigterm;
    process.deadline = now + seconds(sigterm_timeout_s_);
  } else if (process.stage == Stage::kSigterm) {
    report(formatted("[launch] %s ignored SIGTERM; sending SIGKILL", process.spec.name.c_str()));
    kill(process.pid, SIGKILL);
    process.stage = Stage::kSigkill;
  }
}

void ProcessSupervisor::poll() {
  const auto now = Clock::now();
  for (auto& process : processes_) {
    if (process.pid != 0) {
      pump(process.spec.name, process.out, false);
      pump(process.spec.name, process.err, false);
      int wait_status = 0;
      if (waitpid(process.pid, &wait_status, WNOHANG) == process.pid) {
        on_exit(process, wait_status);
        continue;
      }
      escalate(process, now);
    } else if (process.stage == Stage::kRestartPending && now >= process.deadline) {
      ++process.restarts;
      spawn(process);
    }
  }
}

bool ProcessSupervisor::all_stopped() const {
  for (const auto& process : processes_) {
    if (process.pid != 0) return false;
  }
  return true;
}

std::vector<ProcessSupervisor::Status> ProcessSupervisor::status() const {
  std::vector<Status> out;
  for (const auto& process : processes_) {
    out.push_back({process.spec.name, process.pid != 0, process.pid, process.restarts, process.last_exit_code});
  }
  return out;
}

}  // namespace walk::tools
