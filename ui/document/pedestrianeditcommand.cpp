// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "document/pedestrianeditcommand.h"

namespace trajecta::ui {

PedestrianEditCommand::PedestrianEditCommand(CaseDocument* doc, core::PedestrianCase before,
                                             core::PedestrianCase after,
                                             CaseDocument::Change change, QString name,
                                             int mergeKey, const QString& text)
    : QUndoCommand(text), m_doc(doc), m_before(std::move(before)), m_after(std::move(after)),
      m_change(change), m_name(std::move(name)), m_mergeKey(mergeKey)
{
}

void PedestrianEditCommand::undo()
{
    m_doc->restorePedestrian(m_before, m_change, m_name);
}

void PedestrianEditCommand::redo()
{
    m_doc->restorePedestrian(m_after, m_change, m_name);
}

bool PedestrianEditCommand::mergeWith(const QUndoCommand* other)
{
    const auto* o = static_cast<const PedestrianEditCommand*>(other);
    if (m_mergeKey == 0 || o->m_mergeKey != m_mergeKey || o->m_change != m_change ||
        o->m_name != m_name)
        return false;
    m_after = o->m_after;
    return true;
}

} // namespace trajecta::ui
