// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The pulse tables a case names by file. The case file names them relative to its own
// folder (or by an absolute path, docs/case-file-and-cli.md, "A pulse"), so they have to
// travel with the case: a Save into another folder copies them there, and a bundled example,
// which lives in the program's resources where the core cannot read files, is first copied
// with its tables to a folder on disk and opened from there.

#include "casefile/casefile.h"

#include <QString>
#include <QStringList>

namespace trajecta::ui {

/// The pulse tables of `c` named relative to the case's folder, each once, in recorder
/// order, as written in the case.
QStringList relativePulseFiles(const core::Case& c);

/// Before `c` (whose folder is c.baseDir) is saved into the folder `to`: copies each pulse
/// table it names relative to its folder into `to` under the same relative name, so that the
/// saved case reads the same tables. A table already there with the same bytes is left as it
/// is; one with other bytes is never overwritten (false, and `error` names it), nor is a
/// table whose name leads out of the folder ("../a.csv") copied outside it. The tables are
/// read as the case reader reads them (a regular file under the size limit).
bool carryPulseFiles(const core::Case& c, const QString& to, QString* error);

/// Copies the bundled example `name` (":/examples/NAME") and the pulse tables bundled with
/// the examples to the folder "examples" under the application's cache location, replacing
/// earlier copies, and returns the path of the copied case; "" and `error` on failure.
QString extractExample(const QString& name, QString* error);

} // namespace trajecta::ui
