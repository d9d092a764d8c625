#pragma once
/// @file
/// @brief The application's look: a dark palette (Fusion style) or the platform's light one,
/// kept in the settings ("appearance/dark") between runs.

namespace weldcell::widgets {

/// @brief Applies the dark (true) or the default light palette to the whole application.
void applyDarkPalette(bool dark);
/// @brief The stored choice (false when never set).
[[nodiscard]] bool darkPaletteSetting();
/// @brief Stores the choice and applies it.
void setDarkPaletteSetting(bool dark);

}  // namespace weldcell::widgets
