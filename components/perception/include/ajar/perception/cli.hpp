#pragma once
// `ajar kb build -o FILE [--views N] [--objects a,b] [--no-points]` and `ajar kb info FILE [--json]`:
// make and print the knowledge base (config/knowledge_base.proto). Library ajar_perception_cli,
// linked into build/bin/ajar by components/cli.
namespace CLI { class App; }

namespace ajar::perception {
void add_cli_verbs(CLI::App& app);
}  // namespace ajar::perception
