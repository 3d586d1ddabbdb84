// batch.cpp - see batch.hpp.
#include "batch.hpp"

#include <cstdio>

#include "csv.hpp"

namespace kh::cli {

void report(const std::string& command, const std::string& message)
{
    std::fprintf(stderr, "kinhls: %s: %s\n", command.c_str(), message.c_str());
}

int run_batch(std::istream& in, const std::string& command, const std::string& header,
              const RowHandler& handle)
{
    bool malformed = false, internal = false;
    std::fputs(header.c_str(), stdout);
    std::fputc('\n', stdout);
    LineReader reader(in);
    InputLine line;
    while (reader.next(line)) {
        const std::string where = "line " + std::to_string(line.number) + ": ";
        if (!line.error.empty()) {
            report(command, where + line.error);
            malformed = true;
            continue;
        }
        const RowResult r = handle(line.fields);
        if (r.kind == RowResult::Kind::kMalformed) {
            report(command, where + r.message);
            malformed = true;
            continue;
        }
        std::fputs(r.row.c_str(), stdout);
        std::fputc('\n', stdout);
        if (r.kind == RowResult::Kind::kInternal) {
            // flush first so that the message follows the row it concerns
            std::fflush(stdout);
            report(command, where + r.message);
            internal = true;
        }
    }
    if (reader.read_failed()) {
        report(command, "error reading the input");
        malformed = true;
    }
    if (std::fflush(stdout) != 0 || std::ferror(stdout)) {
        report(command, "error writing the output");
        return kExitInternal;
    }
    return internal ? kExitInternal : malformed ? kExitUsage : kExitOk;
}

}  // namespace kh::cli
