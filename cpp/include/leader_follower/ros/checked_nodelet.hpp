#pragma once

#include <nodelet/nodelet.h>

#include <exception>

namespace leader_follower {

// A nodelet whose init() throws on a bad parameter or file: the error is logged in one line
// and thrown on, so the nodelet does not load (`nodelet load` exits non-zero, which ends a
// launch that requires it).
class CheckedNodelet : public nodelet::Nodelet {
 protected:
  virtual void init() = 0;

 private:
  void onInit() final {
    try {
      init();
    } catch (const std::exception& e) {
      NODELET_FATAL("%s", e.what());
      throw;
    }
  }
};

}  // namespace leader_follower
