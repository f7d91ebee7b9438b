#include "speech/speaker.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <stdexcept>

extern char** environ;

namespace cogil {

int run_program(const std::vector<std::string>& argv, const std::string& input,
                const std::string& output) {
  if (argv.empty()) return -1;
  int pipe_fds[2];
  // Close-on-exec, so that children started at the same time from other threads do not hold
  // this pipe open (each would wait for an end of input the other keeps from coming).
  if (pipe2(pipe_fds, O_CLOEXEC) != 0) return -1;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[0], STDIN_FILENO);
  posix_spawn_file_actions_addclose(&actions, pipe_fds[1]);
  if (!output.empty()) {
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, output.c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  }
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(pipe_fds[0]);
  if (spawned == 0) {
    // A child that exits early must not kill us with SIGPIPE.
    struct sigaction ignore {
    }, previous{};
    ignore.sa_handler = SIG_IGN;
    sigaction(SIGPIPE, &ignore, &previous);
    for (std::size_t done = 0; done < input.size();) {
      const ssize_t n = write(pipe_fds[1], input.data() + done, input.size() - done);
      if (n <= 0) break;
      done += static_cast<std::size_t>(n);
    }
    sigaction(SIGPIPE, &previous, nullptr);
  }
  close(pipe_fds[1]);
  if (spawned != 0) return -1;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

void speak(const std::string& text, const std::string& wav_path, const Voice& voice) {
  // The text goes through stdin so that nothing in it is read as an option.
  const int status =
      run_program({"espeak-ng", "-v", voice.name, "-s", std::to_string(voice.words_per_minute),
                   "-p", std::to_string(voice.pitch), "-w", wav_path, "--stdin"},
                  text);
  if (status != 0)
    throw std::runtime_error("espeak-ng " +
                             std::string(status < 0 ? "could not be run" : "failed") + " writing " +
                             wav_path + " (voice " + voice.name + ")");
}

}  // namespace cogil
