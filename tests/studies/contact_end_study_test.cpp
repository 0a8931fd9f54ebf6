// Verifies the contact-end study (studies/contact_end_study.h): one row per variant, each run of
// the slowest staged test (M2) ends at rest or separated within the contact phase, with its
// accelerometer contact time no shorter than the time to common velocity it reached, and the
// variant changes what it names (the brush rows run on the brush tires: their time to common
// velocity differs from the Coulomb row's).
#include "studies/contact_end_study.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/shipped_scenes.h"

namespace sideswipe::studies {
namespace {

TEST(ContactEndStudy, EveryVariantOfM2EndsAtRestOrApart) {
  const ContactEndStudy study = RunContactEndStudy({testing::LoadTest("M2")});
  ASSERT_EQ(study.rows.size(), ContactEndVariants().size());
  for (const ContactEndRow& r : study.rows) {
    SCOPED_TRACE(r.variant);
    EXPECT_TRUE(r.separated || r.end_reason.starts_with("both vehicles at rest")) << r.end_reason;
    EXPECT_LT(r.end_time_s, study.end_time_s + 30.0);
    if (r.reached_common_velocity) {
      EXPECT_GE(r.delta_t_s, r.time_to_common_velocity_s);
    }
    EXPECT_GT(r.target_delta_v_mps, 0.0);
    ASSERT_TRUE(r.measured_duration_s.has_value());  // M2 has Table 3's dt
  }
  // The brush tires change the run: at least 1 ms apart in the time to common velocity.
  EXPECT_GT(
      std::abs(study.rows[2].time_to_common_velocity_s - study.rows[0].time_to_common_velocity_s),
      1e-3);
}

}  // namespace
}  // namespace sideswipe::studies
