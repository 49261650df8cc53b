// The `ajar eval perception` verb (perception_campaign.hpp), added under `ajar eval`.
#pragma once

namespace CLI { class App; }

namespace ajar::eval {

/// Adds `perception` to the `eval` command; returns it so that `eval`'s own callback can tell
/// it was the one parsed.
CLI::App* add_perception_campaign_verb(CLI::App& eval);

}  // namespace ajar::eval
