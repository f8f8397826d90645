// The verbs of `ssltool log`, one file each (cli/log/<verb>.cpp), attached by cli/log/log.cpp.
//
// Each verb has its own Options struct; its attach function declares them on the verb's CLI::App
// (made by log.cpp with the verb's name and summary) and returns what runs the verb once parsed.
#pragma once

#include "cli/command.hpp"

namespace ssl::cli {

Runner attachLogInfo(CLI::App& verb);
Runner attachLogCut(CLI::App& verb);
Runner attachLogIndex(CLI::App& verb);
Runner attachLogRecord(CLI::App& verb);
Runner attachLogExport(CLI::App& verb);
Runner attachLogGenerate(CLI::App& verb);

}  // namespace ssl::cli
