#pragma once
// The algorithm registry: every algorithm the sweep can name.
#include <memory>
#include <span>
#include <string_view>

#include "engine/algorithm.hpp"

namespace pdr::engine {

using AlgorithmFactory = std::unique_ptr<Algorithm> (*)();

/// Factories in registration order (engine/registry.cpp).
std::span<const AlgorithmFactory> algorithm_factories();

/// A fresh instance with default settings, or nullptr when the id is not registered.
std::unique_ptr<Algorithm> make_algorithm(std::string_view id);

}  // namespace pdr::engine
