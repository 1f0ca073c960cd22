// Counted, located diagnostics of bad input (never a crash, never silent).
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace malt::validate {

class Diagnostics {
 public:
  /// Counts one problem of `kind` and keeps its message (the first 200).
  void note(const std::string& kind, const std::string& message) {
    ++counts_[kind];
    if (messages_.size() < 200) messages_.push_back(kind + ": " + message);
  }
  std::int64_t count(const std::string& kind) const {
    const auto it = counts_.find(kind);
    return it == counts_.end() ? 0 : it->second;
  }
  std::int64_t total() const {
    std::int64_t n = 0;
    for (const auto& kv : counts_) n += kv.second;
    return n;
  }
  const std::map<std::string, std::int64_t>& counts() const { return counts_; }
  const std::vector<std::string>& messages() const { return messages_; }

 private:
  std::map<std::string, std::int64_t> counts_;
  std::vector<std::string> messages_;
};

}  // namespace malt::validate
