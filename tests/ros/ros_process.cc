#include "tests/ros/ros_process.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace kg::testing {
namespace {

int FreePort() {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  if (fd < 0 || bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0)
    throw std::runtime_error("no free port on 127.0.0.1");
  socklen_t len = sizeof a;
  getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
  close(fd);
  return ntohs(a.sin_port);
}

bool Accepts(int port) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = htons(port);
  const bool ok = connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
  close(fd);
  return ok;
}

int Decode(int status) { return WIFEXITED(status) ? WEXITSTATUS(status) : -1; }

// Sets the environment roscore and the nodes read, and returns the master's URI.
std::string SetRosEnvironment(int port, const std::filesystem::path& dir) {
  const std::string uri = "http://127.0.0.1:" + std::to_string(port);
  std::filesystem::create_directories(dir / "ros_home");
  std::filesystem::create_directories(dir / "ros_log");
  setenv("ROS_MASTER_URI", uri.c_str(), 1);
  setenv("ROS_IP", "127.0.0.1", 1);
  unsetenv("ROS_HOSTNAME");
  setenv("ROS_HOME", (dir / "ros_home").c_str(), 1);
  setenv("ROS_LOG_DIR", (dir / "ros_log").c_str(), 1);
  // roscore, roslaunch and the generators are Debian's Python programs: the
  // pyenv interpreter first on PATH has none of their modules.
  const char* path = std::getenv("PATH");
  setenv("PATH", ("/usr/bin:" + std::string(path ? path : "")).c_str(), 1);
  return uri;
}

}  // namespace

ChildProcess::ChildProcess(const std::vector<std::string>& argv, const std::filesystem::path& log)
    : log_(log) {
  pid_ = fork();
  if (pid_ < 0) throw std::runtime_error("fork failed");
  if (pid_ == 0) {
    setpgid(0, 0);
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      dup2(fd, 1);
      dup2(fd, 2);
      close(fd);
    }
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execv(args[0], args.data());
    _exit(127);
  }
  setpgid(pid_, pid_);
}

ChildProcess::~ChildProcess() { Stop(); }

int ChildProcess::Wait(double timeout) {
  if (exited_) return Decode(status_);
  const auto t0 = std::chrono::steady_clock::now();
  while (true) {
    if (waitpid(pid_, &status_, WNOHANG) == pid_) {
      exited_ = true;
      return Decode(status_);
    }
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > timeout)
      return -2;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

int ChildProcess::Stop(double grace) {
  if (exited_ || pid_ <= 0) return exited_ ? Decode(status_) : -1;
  kill(pid_, SIGINT);
  if (Wait(grace) != -2) return Decode(status_);
  kill(-pid_, SIGKILL);
  waitpid(pid_, &status_, 0);
  exited_ = true;
  return Decode(status_);
}

std::string ChildProcess::LogText() const {
  std::ifstream in(log_);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

RosCore::RosCore(const std::filesystem::path& dir)
    : port_(FreePort()),
      uri_(SetRosEnvironment(port_, dir)),
      dir_(dir),
      process_({"/usr/bin/python3", "/usr/bin/roscore", "-p", std::to_string(port_)},
               dir / "roscore.log") {
  const auto t0 = std::chrono::steady_clock::now();
  while (!Accepts(port_)) {
    if (process_.Wait(0.0) != -2) throw std::runtime_error("roscore exited: " + process_.LogText());
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > 20.0)
      throw std::runtime_error("roscore did not accept connections on port " +
                               std::to_string(port_) + " within 20 s");
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

}  // namespace kg::testing
