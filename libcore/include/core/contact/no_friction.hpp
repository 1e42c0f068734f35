// SPDX-License-Identifier: MIT
/// NoFriction: the tangential model of frictionless grains (emulsions): no force, no memory.
#pragma once

#include "core/contact/contact_geometry.hpp"

namespace core::contact {

/// Zero tangential force. Its History is empty and it needs no rotation, so a law built with it
/// carries no contact store and its pair loop contains no tangential code.
struct NoFriction {
    struct Params {};
    struct History {};
    static constexpr bool hasHistory = false;
    static constexpr bool needsRotation = false;
    Params params;
};

} // namespace core::contact
