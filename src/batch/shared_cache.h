// Values that several runs of a batch share, each built by the first of its uses and released
// after the last: a grid point's scene. Memory holds the values in use only.
#pragma once

#include <functional>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <vector>

namespace mmbench {

template <class T>
class SharedCache {
 public:
  using Ptr = std::shared_ptr<const T>;

  // uses[key]: how many times the value of `key` will be acquired
  explicit SharedCache(std::vector<int> uses) : unacquired_(std::move(uses)) {}

  // The value of `key`, built by `build` at its first use (a throw is every use's), shared by the
  // others (which wait for it); held here until its last use acquires it, then by the uses alone.
  Ptr Acquire(int key, const std::function<Ptr()>& build) {
    std::promise<Ptr> built;
    std::shared_future<Ptr> ready;
    bool first = false;
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      auto it = held_.find(key);
      if (it == held_.end()) {
        it = held_.emplace(key, built.get_future().share()).first;
        first = true;
      }
      ready = it->second;
      if (--unacquired_[key] == 0) held_.erase(it);
    }
    if (first) {
      try {
        built.set_value(build());
      } catch (...) {
        built.set_exception(std::current_exception());
      }
    }
    return ready.get();
  }

 private:
  std::mutex mutex_;
  std::vector<int> unacquired_;
  std::map<int, std::shared_future<Ptr>> held_;
};

}  // namespace mmbench
