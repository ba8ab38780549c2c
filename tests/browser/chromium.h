#pragma once

// Drives a headless Chromium over the DevTools protocol on a pair of pipes (--remote-debugging-pipe): no
// network port, no client library, one page.
#include <chrono>
#include <deque>
#include <filesystem>
#include <optional>
#include <string>
#include <sys/types.h>

#include <nlohmann/json.hpp>

namespace groundhog::testing {

class Chromium {
 public:
  /// The browser to use: $GROUNDHOG_CHROMIUM, else the first of chromium, chromium-browser, google-chrome on
  /// the PATH; none when there is none.
  static std::optional<std::filesystem::path> find();

  /// Starts the browser with a profile of its own under `scratch`, a window of the given size [px], and
  /// attaches to its page. Throws std::runtime_error when it cannot.
  Chromium(const std::filesystem::path& binary, const std::filesystem::path& scratch, int width = 1400,
           int height = 1000);
  ~Chromium();
  Chromium(const Chromium&) = delete;
  Chromium& operator=(const Chromium&) = delete;

  /// Calls a method on the page and returns its result; throws on a protocol error or after `timeout`.
  nlohmann::json call(const std::string& method, const nlohmann::json& params = nlohmann::json::object());

  /// Opens a URL and waits for its load event.
  void open(const std::string& url);
  /// Evaluates a JavaScript expression on the page and returns its value (promises awaited).
  nlohmann::json eval(const std::string& expression);
  /// Presses and releases a key, as the keyboard would (key names as KeyboardEvent.key: "ArrowRight").
  void press(const std::string& key);
  /// A left click at a point of the page's viewport [CSS px].
  void click(double x, double y);
  /// Waits until `expression` is true on the page; false after `timeout`.
  bool wait_for(const std::string& expression, std::chrono::milliseconds timeout = std::chrono::seconds(10));
  /// The events of a domain enabled, received since the last call, oldest first.
  std::deque<nlohmann::json> take_events();

 private:
  nlohmann::json send(const std::string& method, const nlohmann::json& params, bool to_page);
  nlohmann::json receive(std::chrono::steady_clock::time_point deadline);
  void wait_event(const std::string& method, std::chrono::milliseconds timeout);

  pid_t pid_ = -1;
  int to_browser_ = -1;
  int from_browser_ = -1;
  int next_id_ = 1;
  std::string session_;
  std::string buffer_;
  std::deque<nlohmann::json> events_;
  std::chrono::milliseconds timeout_{30000};
};

}  // namespace groundhog::testing
