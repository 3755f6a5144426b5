#pragma once
// Checks of numeric options that refuse NaN and infinities and print their bounds with few
// digits (CLI11's PositiveNumber and NonNegativeNumber accept NaN and print the largest double
// with its 309 digits).
#include <CLI/CLI.hpp>

namespace aiauv::cli {

/// A finite number >= min (> min when strict).
CLI::Validator finiteAtLeast(double min, bool strict = false);

/// A finite number in [min, max].
CLI::Validator finiteBetween(double min, double max);

/// Any finite number.
CLI::Validator finiteNumber();

/// A read deadline in seconds: 0 (never) or a finite positive number up to kMaxReadTimeoutS
/// (about a year; larger values would overflow the timer and mean no deadline at all).
CLI::Validator readTimeoutSeconds();

}  // namespace aiauv::cli
