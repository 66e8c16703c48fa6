#pragma once
// Processes of the ROS tests: a roscore of the test's own, on a free port
// of 127.0.0.1, with ROS_HOME and ROS_LOG_DIR in a temporary folder, and
// the nodes the test starts; each started in a process group of its own
// and stopped by its process id (SIGINT, then SIGKILL to its group after a
// grace period).

#include <sys/types.h>

#include <filesystem>
#include <string>
#include <vector>

namespace kg::testing {

class ChildProcess {
 public:
  // Starts `argv` (argv[0] a path), stdout and stderr into `log`.
  ChildProcess(const std::vector<std::string>& argv, const std::filesystem::path& log);
  ~ChildProcess();  // Stop()
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  // SIGINT, up to `grace` seconds for it to exit, then SIGKILL to its group.
  // Returns its exit status (-1 when it died of a signal). Idempotent.
  int Stop(double grace = 5.0);
  // Waits up to `timeout` seconds for it to exit by itself; its exit status,
  // or -2 when it is still running (then it is left running).
  int Wait(double timeout);
  const std::filesystem::path& log() const { return log_; }
  // The log's text (for failure messages).
  std::string LogText() const;

 private:
  pid_t pid_ = -1;
  int status_ = -1;
  bool exited_ = false;
  std::filesystem::path log_;
};

// A roscore for this test process. The constructor picks a free port,
// sets ROS_MASTER_URI, ROS_IP, ROS_HOME and ROS_LOG_DIR in this process's
// environment (the nodes it starts inherit them), starts roscore and waits
// until the master accepts connections (throws std::runtime_error after
// 20 s). The destructor stops it by its pid.
class RosCore {
 public:
  explicit RosCore(const std::filesystem::path& dir);
  const std::string& uri() const { return uri_; }
  int port() const { return port_; }

 private:
  int port_ = 0;
  std::string uri_;
  std::filesystem::path dir_;
  ChildProcess process_;
};

}  // namespace kg::testing
