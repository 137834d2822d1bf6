#pragma once
// A DDS entity handle that deletes its entity (and Cyclone the entity's children) when it goes.
// Deleting a reader waits for a listener call in progress, so an owner that deletes its reader
// first may free what the listener uses afterwards.
#include <string>

#include <dds/dds.h>

namespace codrive::dds {

class Entity {
 public:
  Entity() = default;
  /// Takes a handle from a dds_create_... call; throws std::runtime_error naming `what` and
  /// Cyclone's reason when the call failed (a negative handle).
  Entity(dds_entity_t handle, const std::string& what);
  ~Entity() { reset(); }
  Entity(Entity&& other) noexcept : handle_(other.handle_) { other.handle_ = 0; }
  Entity& operator=(Entity&& other) noexcept;
  Entity(const Entity&) = delete;
  Entity& operator=(const Entity&) = delete;

  dds_entity_t get() const { return handle_; }
  /// Deletes the entity now (nothing when there is none).
  void reset();

 private:
  dds_entity_t handle_ = 0;
};

/// Throws std::runtime_error naming `what` and Cyclone's reason when `rc` is an error.
void checkDds(dds_return_t rc, const std::string& what);

}  // namespace codrive::dds
