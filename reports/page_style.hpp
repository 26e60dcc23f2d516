// The style sheet of ctrlbench's HTML pages (a report's and a tuning's): one look for both.
#pragma once

namespace ctrlbench {

inline constexpr const char* kPageStyle = R"(
body { font-family: sans-serif; max-width: 75em; margin: 2em auto; padding: 0 1em; color: #222; }
table { border-collapse: collapse; margin: 0.5em 0 1.5em; font-size: 0.9em; }
th, td { border-bottom: 1px solid #ccc; padding: 0.25em 0.6em; }
th { border-bottom: 2px solid #444; text-align: left; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
figure { margin: 1em 0; } figure svg { max-width: 100%; height: auto; }
pre { background: #f6f6f6; padding: 0.6em; overflow-x: auto; font-size: 0.8em; }
.ok { color: #060; } .diverged, .error { color: #a00; }
)";

}  // namespace ctrlbench
