#include "walk_tools/config_check.hpp"

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <sstream>

extern char** environ;

namespace walk::tools {
namespace {

using Clock = std::chrono::steady_clock;

// Starts argv with stdout and stderr on one pipe (returned in `output_fd`); -1 and errno when it cannot.
pid_t spawn_with_output(const std::vector<std::string>& args, int& output_fd) {
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) return -1;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, fds[1], 1);
  posix_spawn_file_actions_adddup2(&actions, fds[1], 2);
  std::vector<char*> argv;
  argv.reserve(args.size() + 1);
  for (const auto& arg : args) argv.push_back(const_cast<char*>(arg.c_str()));
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int error = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(fds[1]);
  if (error != 0) {
    close(fds[0]);
    errno = error;
    return -1;
  }
  output_fd = fds[0];
  return pid;
}

// Reads until the writer closes the pipe or the deadline passes; false on the deadline.
bool read_all(int fd, Clock::time_point deadline, std::string& out) {
  char buffer[4096];
  while (true) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    if (left <= 0) return false;
    pollfd item{fd, POLLIN, 0};
    if (poll(&item, 1, static_cast<int>(left)) <= 0) continue;  // the deadline is checked above
    const ssize_t n = read(fd, buffer, sizeof buffer);
    if (n == 0) return true;
    if (n > 0) out.append(buffer, static_cast<std::size_t>(n));
    if (n < 0 && errno != EINTR) return true;
  }
}

// The line that says why: the last one, without CLI11's "Run with --help" hint after a usage error.
std::string error_line(const std::string& output) {
  std::istringstream lines(output);
  std::string line, last;
  while (std::getline(lines, line)) {
    if (!line.empty() && line.rfind("Run with --help", 0) != 0) last = line;
  }
  return last;
}

std::string exit_text(int status) {
  if (WIFEXITED(status)) return "exit code " + std::to_string(WEXITSTATUS(status));
  return std::string("killed by signal ") + std::to_string(WTERMSIG(status));
}

}  // namespace

ConfigCheck check_config(const ProcessSpec& spec, double timeout_s) {
  std::vector<std::string> args = command_line(spec);
  args.push_back("--check-config");
  ConfigCheck check;
  int fd = -1;
  const pid_t pid = spawn_with_output(args, fd);
  if (pid < 0) {
    check.reason = "cannot start " + spec.executable + ": " + std::strerror(errno);
    return check;
  }
  const auto deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s));
  const bool ended = read_all(fd, deadline, check.output);
  close(fd);
  if (!ended) kill(pid, SIGKILL);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  check.ok = ended && WIFEXITED(status) && WEXITSTATUS(status) == 0;
  if (!ended) {
    check.reason = "no answer to --check-config within " + std::to_string(static_cast<int>(timeout_s)) + " s";
  } else if (!check.ok) {
    const std::string line = error_line(check.output);
    check.reason = (line.empty() ? "" : line + " ") + "(" + exit_text(status) + ")";
  }
  return check;
}

}  // namespace walk::tools
