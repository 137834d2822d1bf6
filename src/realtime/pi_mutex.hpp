#pragma once
// A mutex with priority inheritance (PTHREAD_PRIO_INHERIT): a real-time thread that waits for it
// lends its priority to the holder, so a holder on the normal scheduler (a transport's receive
// thread sending into a link) is not starved by other real-time threads while the real-time one
// waits: no priority inversion. A BasicLockable for std::lock_guard.
#include <pthread.h>

namespace codrive::rt {

class PiMutex {
 public:
  PiMutex() {
    pthread_mutexattr_t attr;
    pthread_mutexattr_init(&attr);
    pthread_mutexattr_setprotocol(&attr, PTHREAD_PRIO_INHERIT);
    pthread_mutex_init(&mutex_, &attr);
    pthread_mutexattr_destroy(&attr);
  }
  ~PiMutex() { pthread_mutex_destroy(&mutex_); }
  PiMutex(const PiMutex&) = delete;
  PiMutex& operator=(const PiMutex&) = delete;

  void lock() { pthread_mutex_lock(&mutex_); }
  void unlock() { pthread_mutex_unlock(&mutex_); }

 private:
  pthread_mutex_t mutex_;
};

}  // namespace codrive::rt
