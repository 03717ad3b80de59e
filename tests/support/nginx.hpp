#pragma once
// Debian's nginx serving a directory on a loopback port, for the tests that read terrain
// packages over HTTP: started by the constructor, stopped by stop() or the destructor, started
// again on the same port by start() (a server that went away and came back). `locations` is
// put into the server block as it is (e.g. a location that answers 500).

#include "core/error.hpp"
#include "support/test_paths.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

namespace littoral::test {

class Nginx {
 public:
  explicit Nginx(const std::filesystem::path& root, const std::string& locations = "")
      : dir_(fresh_output_dir("nginx/" + std::to_string(getpid()) + "-" +
                              std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()))),
        port_(free_port()) {
    std::ofstream(dir_ / "nginx.conf")
        << "daemon off;\nmaster_process off;\nworker_processes 1;\n"
        << "error_log " << (dir_ / "error.log").string() << ";\n"
        << "pid " << (dir_ / "nginx.pid").string() << ";\n"
        << "events { worker_connections 64; }\nhttp {\n  access_log off;\n"
        << "  client_body_temp_path " << dir_.string() << "/body;\n"
        << "  proxy_temp_path " << dir_.string() << "/proxy;\n"
        << "  fastcgi_temp_path " << dir_.string() << "/fastcgi;\n"
        << "  uwsgi_temp_path " << dir_.string() << "/uwsgi;\n"
        << "  scgi_temp_path " << dir_.string() << "/scgi;\n"
        << "  server { listen 127.0.0.1:" << port_ << "; root " << root.string() << ";\n"
        << locations << "\n  }\n}\n";
    start();
  }
  ~Nginx() { stop(); }
  Nginx(const Nginx&) = delete;
  Nginx& operator=(const Nginx&) = delete;

  std::string url() const { return "http://127.0.0.1:" + std::to_string(port_); }

  void start() {
    pid_ = fork();
    if (pid_ == 0) {
      const std::string conf = (dir_ / "nginx.conf").string(), prefix = dir_.string() + "/",
                        log = (dir_ / "startup.log").string();
      execl("/usr/sbin/nginx", "nginx", "-p", prefix.c_str(), "-e", log.c_str(), "-c",
            conf.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
    for (int i = 0; i < 100 && !accepting(); ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    if (!accepting()) {
      stop();
      throw RuntimeFailure("nginx did not start on port " + std::to_string(port_) +
                           " (is Debian's nginx installed? scripts/setup.sh installs it); see " +
                           dir_.string());
    }
  }

  void stop() {
    if (pid_ > 0) {
      kill(pid_, SIGTERM);
      waitpid(pid_, nullptr, 0);
      pid_ = -1;
    }
  }

 private:
  static int free_port() {
    const int socket_fd = socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    bind(socket_fd, reinterpret_cast<sockaddr*>(&address), sizeof address);
    socklen_t length = sizeof address;
    getsockname(socket_fd, reinterpret_cast<sockaddr*>(&address), &length);
    close(socket_fd);
    return ntohs(address.sin_port);
  }
  bool accepting() const {
    const int socket_fd = socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_port = htons(static_cast<std::uint16_t>(port_));
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    const bool ok = connect(socket_fd, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0;
    close(socket_fd);
    return ok;
  }

  std::filesystem::path dir_;
  int port_ = 0;
  pid_t pid_ = -1;
};

}  // namespace littoral::test
