// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "document/edreditcommand.h"

namespace trajecta::ui {

EdrEditCommand::EdrEditCommand(CaseDocument* doc, std::optional<core::EdrCase> before,
                               std::optional<core::EdrCase> after, int mergeKey,
                               const QString& text)
    : QUndoCommand(text), m_doc(doc), m_before(std::move(before)), m_after(std::move(after)),
      m_mergeKey(mergeKey)
{
}

void EdrEditCommand::undo()
{
    m_doc->restoreEdr(m_before);
}

void EdrEditCommand::redo()
{
    m_doc->restoreEdr(m_after);
}

bool EdrEditCommand::mergeWith(const QUndoCommand* other)
{
    // Only the steps of one drag merge; the step keeps the name of the drag's first edit.
    const auto* o = static_cast<const EdrEditCommand*>(other);
    if (m_mergeKey == 0 || o->m_mergeKey != m_mergeKey)
        return false;
    m_after = o->m_after;
    return true;
}

} // namespace trajecta::ui
