// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// One undoable edit of the EDR section: the section before and after. Edits with the same
// non-zero merge key (one drag of a recorder or of the impulse centroid) merge into one step.

#include "document/casedocument.h"

#include <QUndoCommand>

#include <optional>

namespace trajecta::ui {

class EdrEditCommand : public QUndoCommand {
public:
    EdrEditCommand(CaseDocument* doc, std::optional<core::EdrCase> before,
                   std::optional<core::EdrCase> after, int mergeKey, const QString& text);

    void undo() override;
    void redo() override;
    int id() const override { return 2; }
    bool mergeWith(const QUndoCommand* other) override;

private:
    CaseDocument* m_doc;
    std::optional<core::EdrCase> m_before, m_after;
    int m_mergeKey;
};

} // namespace trajecta::ui
