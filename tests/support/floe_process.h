// The floe binary run as a user runs it, in a child process. A test that
// includes this defines FLOE_BINARY (tests/CMakeLists.txt:
// target_compile_definitions(... FLOE_BINARY="$<TARGET_FILE:floe>")).
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fcntl.h>
#include <sys/wait.h>
#include <sys/types.h>
#include <unistd.h>

namespace floe::test
{
  /// Start `floe args...` in `cwd` with stdout and stderr into `log`;
  /// returns its pid (wait for it with waitpid).
  inline pid_t spawn_floe(const std::vector<std::string> &args, const std::filesystem::path &log,
                          const std::filesystem::path &cwd)
  {
    const pid_t pid = ::fork();
    if (pid == 0)
      {
        const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        ::dup2(fd, 1);
        ::dup2(fd, 2);
        if (::chdir(cwd.c_str()) != 0)
          ::_exit(126);
        std::vector<char *> argv{const_cast<char *>(FLOE_BINARY)};
        for (const auto &a : args)
          argv.push_back(const_cast<char *>(a.c_str()));
        argv.push_back(nullptr);
        ::execv(FLOE_BINARY, argv.data());
        ::_exit(127);
      }
    return pid;
  }

  /// Run `floe args...` in `cwd` (output into `log`) and wait: its exit
  /// status, or 128 + the signal that ended it.
  inline int run_floe(const std::vector<std::string> &args, const std::filesystem::path &log,
                      const std::filesystem::path &cwd)
  {
    const pid_t pid    = spawn_floe(args, log, cwd);
    int         status = 0;
    ::waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }

  /// A whole text file ("" if it cannot be read).
  inline std::string read_text(const std::filesystem::path &file)
  {
    std::ifstream     in(file);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
} // namespace floe::test
