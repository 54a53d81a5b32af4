// Force-included into every ExoGuard translation unit (see cmake/SimbodyAbiGuard.cmake).
// Debian's Simbody is built without NDEBUG; its State has extra members unless NDEBUG is defined,
// so mixing the two corrupts the heap. Fail the build instead of crashing at run time.
#pragma once
#if defined(NDEBUG) && defined(EXOGUARD_SIMBODY_DEBUG_ABI) && EXOGUARD_SIMBODY_DEBUG_ABI
#error "ExoGuard: NDEBUG is defined but the Simbody library was built without it (Debian's libsimbody-dev). Remove -DNDEBUG, or configure with -DEXOGUARD_SIMBODY_NDEBUG_ABI=ON against a Simbody built with NDEBUG. See README, 'Simbody and NDEBUG'."
#endif
