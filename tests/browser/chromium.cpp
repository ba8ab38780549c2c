#include "browser/chromium.h"

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <poll.h>
#include <stdexcept>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

namespace groundhog::testing {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// Key codes Chromium needs beside the key's name, so that the page sees a real keydown.
int key_code(const std::string& key) {
  if (key == "ArrowLeft") return 37;
  if (key == "ArrowUp") return 38;
  if (key == "ArrowRight") return 39;
  if (key == "ArrowDown") return 40;
  if (key == "PageUp") return 33;
  if (key == "PageDown") return 34;
  if (key == "Home") return 36;
  if (key == "End") return 35;
  throw std::invalid_argument("no key code for " + key);
}

void write_all(int fd, const std::string& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw std::runtime_error(std::string("chromium: write: ") + std::strerror(errno));
    done += static_cast<std::size_t>(n);
  }
}

}  // namespace

std::optional<fs::path> Chromium::find() {
  if (const char* chosen = std::getenv("GROUNDHOG_CHROMIUM"); chosen != nullptr && *chosen != '\0')
    return fs::path(chosen);
  const char* path = std::getenv("PATH");
  if (path == nullptr) return std::nullopt;
  for (const char* name : {"chromium", "chromium-browser", "google-chrome"}) {
    std::string dirs = path;
    std::size_t start = 0;
    while (start <= dirs.size()) {
      std::size_t end = dirs.find(':', start);
      if (end == std::string::npos) end = dirs.size();
      const fs::path candidate = fs::path(dirs.substr(start, end - start)) / name;
      if (::access(candidate.c_str(), X_OK) == 0) return candidate;
      start = end + 1;
    }
  }
  return std::nullopt;
}

Chromium::Chromium(const fs::path& binary, const fs::path& scratch, int width, int height) {
  int commands[2];
  int replies[2];
  if (::pipe2(commands, O_CLOEXEC) != 0 || ::pipe2(replies, O_CLOEXEC) != 0)
    throw std::runtime_error("chromium: pipe failed");
  const fs::path profile = scratch / "chromium-profile";
  fs::create_directories(profile);
  const std::string size = "--window-size=" + std::to_string(width) + "," + std::to_string(height);
  const std::string data_dir = "--user-data-dir=" + profile.string();
  const std::string log = (scratch / "chromium.log").string();
  // --no-sandbox: CI runs as root, where Chromium's sandbox refuses to start.
  std::vector<std::string> args = {binary.string(),
                                   "--headless",
                                   "--no-sandbox",
                                   "--disable-gpu",
                                   "--no-first-run",
                                   "--no-default-browser-check",
                                   "--disable-extensions",
                                   "--disable-dev-shm-usage",
                                   "--remote-debugging-pipe",
                                   data_dir,
                                   size,
                                   "about:blank"};
  pid_ = ::fork();
  if (pid_ < 0) throw std::runtime_error("chromium: fork failed");
  if (pid_ == 0) {
    // The protocol's pipes are the child's fds 3 (commands in) and 4 (replies out). Lifted clear of 3 and 4
    // first, so that one dup2 cannot close the other's source.
    const int in = ::fcntl(commands[0], F_DUPFD_CLOEXEC, 10);
    const int out = ::fcntl(replies[1], F_DUPFD_CLOEXEC, 10);
    if (in < 0 || out < 0 || ::dup2(in, 3) < 0 || ::dup2(out, 4) < 0) ::_exit(127);
    const int log_fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (log_fd >= 0) {
      ::dup2(log_fd, STDOUT_FILENO);
      ::dup2(log_fd, STDERR_FILENO);
    }
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  ::close(commands[0]);
  ::close(replies[1]);
  to_browser_ = commands[1];
  from_browser_ = replies[0];

  // The page the browser opened with, attached in flat mode: its commands carry the session's id.
  const nlohmann::json targets = send("Target.getTargets", nlohmann::json::object(), false);
  std::string target;
  for (const auto& t : targets.at("targetInfos"))
    if (t.at("type") == "page") target = t.at("targetId");
  if (target.empty())
    target = send("Target.createTarget", {{"url", "about:blank"}}, false).at("targetId").get<std::string>();
  session_ = send("Target.attachToTarget", {{"targetId", target}, {"flatten", true}}, false).at("sessionId");
  call("Page.enable");
  call("Runtime.enable");
}

Chromium::~Chromium() {
  if (to_browser_ >= 0) {
    try {
      send("Browser.close", nlohmann::json::object(), false);
    } catch (const std::exception&) {
    }
    ::close(to_browser_);
  }
  if (from_browser_ >= 0) ::close(from_browser_);
  if (pid_ > 0) {
    // Closed pipes end it; a browser still there after a while is killed.
    for (int i = 0; i < 100; ++i) {
      if (::waitpid(pid_, nullptr, WNOHANG) == pid_) return;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, nullptr, 0);
  }
}

nlohmann::json Chromium::send(const std::string& method, const nlohmann::json& params, bool to_page) {
  const int id = next_id_++;
  nlohmann::json message = {{"id", id}, {"method", method}, {"params", params}};
  if (to_page) message["sessionId"] = session_;
  write_all(to_browser_, message.dump() + '\0');
  const auto deadline = Clock::now() + timeout_;
  for (;;) {
    nlohmann::json reply = receive(deadline);
    if (reply.contains("id") && reply.at("id") == id) {
      if (reply.contains("error"))
        throw std::runtime_error("chromium: " + method + ": " + reply.at("error").dump());
      return reply.value("result", nlohmann::json::object());
    }
    if (reply.contains("method")) events_.push_back(std::move(reply));
  }
}

nlohmann::json Chromium::receive(Clock::time_point deadline) {
  for (;;) {
    if (const std::size_t end = buffer_.find('\0'); end != std::string::npos) {
      nlohmann::json message = nlohmann::json::parse(buffer_.substr(0, end));
      buffer_.erase(0, end + 1);
      return message;
    }
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    if (left <= 0) throw std::runtime_error("chromium: no reply in time");
    pollfd p{from_browser_, POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(left));
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) continue;
    char chunk[65536];
    const ssize_t n = ::read(from_browser_, chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw std::runtime_error("chromium: the browser closed its pipe (see chromium.log)");
    buffer_.append(chunk, static_cast<std::size_t>(n));
  }
}

void Chromium::wait_event(const std::string& method, std::chrono::milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  for (auto it = events_.begin(); it != events_.end(); ++it)
    if (it->at("method") == method) {
      events_.erase(it);
      return;
    }
  for (;;) {
    nlohmann::json message = receive(deadline);
    if (message.contains("method") && message.at("method") == method) return;
    if (message.contains("method")) events_.push_back(std::move(message));
  }
}

nlohmann::json Chromium::call(const std::string& method, const nlohmann::json& params) {
  return send(method, params, true);
}

void Chromium::open(const std::string& url) {
  events_.clear();
  const nlohmann::json result = call("Page.navigate", {{"url", url}});
  if (result.contains("errorText")) throw std::runtime_error("chromium: " + url + ": " + result.dump());
  wait_event("Page.loadEventFired", timeout_);
}

nlohmann::json Chromium::eval(const std::string& expression) {
  const nlohmann::json result =
      call("Runtime.evaluate", {{"expression", expression}, {"returnByValue", true}, {"awaitPromise", true}});
  if (result.contains("exceptionDetails"))
    throw std::runtime_error("chromium: " + expression + ": " + result.at("exceptionDetails").dump());
  return result.at("result").value("value", nlohmann::json());
}

void Chromium::press(const std::string& key) {
  const int code = key_code(key);
  for (const char* type : {"rawKeyDown", "keyUp"})
    call("Input.dispatchKeyEvent", {{"type", type},
                                    {"key", key},
                                    {"code", key},
                                    {"windowsVirtualKeyCode", code},
                                    {"nativeVirtualKeyCode", code}});
}

void Chromium::click(double x, double y) {
  for (const char* type : {"mousePressed", "mouseReleased"})
    call("Input.dispatchMouseEvent",
         {{"type", type}, {"x", x}, {"y", y}, {"button", "left"}, {"buttons", 1}, {"clickCount", 1}});
}

bool Chromium::wait_for(const std::string& expression, std::chrono::milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  while (Clock::now() < deadline) {
    if (eval("Boolean(" + expression + ")").get<bool>()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

std::deque<nlohmann::json> Chromium::take_events() {
  std::deque<nlohmann::json> taken;
  taken.swap(events_);
  return taken;
}

}  // namespace groundhog::testing
