# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 The Trajecta authors

# Statistics shared by every Monte Carlo: the one random-number generator with its
# stream-per-chunk seeding, the distributions of case-file uncertainties truncated to
# physical limits, the one percentile rule, and the threads kept between a run's phases.
trajecta_core_library(trajecta_stats random.h random.cpp sampling.h sampling.cpp percentile.h percentile.cpp
                      workers.h workers.cpp)
    target_link_libraries(trajecta_stats PUBLIC trajecta_units Threads::Threads)
