// The domain of ROS_DOMAIN_ID's value, as ROS 2 reads it.
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "dds/dds_config.hpp"

namespace codrive::dds {
namespace {

TEST(DdsConfig, DomainOfRosDomainId) {
  EXPECT_EQ(domainIdOf(nullptr), 0);
  EXPECT_EQ(domainIdOf(""), 0);
  EXPECT_EQ(domainIdOf("0"), 0);
  EXPECT_EQ(domainIdOf("42"), 42);
  EXPECT_EQ(domainIdOf("232"), 232);
  EXPECT_EQ(ddsConfigOf("7").domain_id, 7);
  EXPECT_EQ(ddsConfigOf(nullptr).topic_prefix, "codrive/");
}

TEST(DdsConfig, ABadRosDomainIdIsAnInputError) {
  for (const char* bad : {"233", "-1", "4 2", "abc", "1e3", "99999999999999999999"})
    EXPECT_THROW(domainIdOf(bad), InputError) << bad;
}

}  // namespace
}  // namespace codrive::dds
