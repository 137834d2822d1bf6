#include "dds/entity.hpp"

#include <stdexcept>

namespace codrive::dds {

void checkDds(dds_return_t rc, const std::string& what) {
  if (rc < 0) throw std::runtime_error("dds: " + what + ": " + dds_strretcode(rc));
}

Entity::Entity(dds_entity_t handle, const std::string& what) {
  checkDds(handle, what);
  handle_ = handle;
}

Entity& Entity::operator=(Entity&& other) noexcept {
  if (this != &other) {
    reset();
    handle_ = other.handle_;
    other.handle_ = 0;
  }
  return *this;
}

void Entity::reset() {
  // An entity its parent's deletion already took reports "already deleted": nothing to do.
  if (handle_ > 0) (void)dds_delete(handle_);
  handle_ = 0;
}

}  // namespace codrive::dds
