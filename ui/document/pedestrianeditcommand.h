// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// One undoable edit of the pedestrian analysis: the analysis before and after. Edits of
// the same field with the same non-zero merge key (one slider drag) merge into one step.

#include "document/casedocument.h"

#include <QUndoCommand>

namespace trajecta::ui {

class PedestrianEditCommand : public QUndoCommand {
public:
    PedestrianEditCommand(CaseDocument* doc, core::PedestrianCase before,
                          core::PedestrianCase after, CaseDocument::Change change, QString name,
                          int mergeKey, const QString& text);

    void undo() override;
    void redo() override;
    int id() const override { return 1; }
    bool mergeWith(const QUndoCommand* other) override;

private:
    CaseDocument* m_doc;
    core::PedestrianCase m_before, m_after;
    CaseDocument::Change m_change;
    QString m_name;
    int m_mergeKey;
};

} // namespace trajecta::ui
