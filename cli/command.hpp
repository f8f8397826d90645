// The registration table of ssltool's subcommands and what main hands each of them.
//
// Each subcommand lives in cli/cmd_<name>.cpp with an Options struct, `setup` (declares options on
// its CLI::App, nothing else) and `run` (library call and printing). main.cpp registers them all
// from commands() below, adds the options every subcommand shares (--params, --division) to each
// subcommand and each of its verbs, makes every option refuse an empty value (cli/options.hpp),
// loads the parameters and decides the exit code: subcommands never exit.
#pragma once

#include <functional>
#include <span>
#include <string_view>

#include <CLI/CLI.hpp>

#include "ssltool/params/params.hpp"

namespace ssl::cli {

/// What a subcommand's run gets besides its own options.
struct Context {
  const Params& params;   ///< defaults + division + --params overlay, validated
  std::string_view name;  ///< the subcommand's name, for messages
};

/// Declares a subcommand's options on `app` and returns the function that runs it once parsed.
using Runner = std::function<void(const Context&)>;
using Attach = Runner (*)(CLI::App& app);

struct Command {
  std::string_view name;
  std::string_view summary;  ///< one line for `ssltool --help`
  Attach attach;
};

/// Every subcommand, in the order `ssltool --help` lists them.
std::span<const Command> commands();

/// The runner of a subcommand whose issue has not landed: it refuses with exit code 1.
Runner notLanded(std::string_view name, std::string_view issue);

}  // namespace ssl::cli
