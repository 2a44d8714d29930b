// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "panels/panelscrollarea.h"

#include <QEvent>
#include <QScrollArea>
#include <QScrollBar>

namespace trajecta::ui {

namespace {

class PanelScrollArea : public QScrollArea {
public:
    QSize minimumSizeHint() const override
    {
        QSize s = QScrollArea::minimumSizeHint();
        if (widget())
            s.setWidth(widget()->minimumSizeHint().width() +
                       verticalScrollBar()->sizeHint().width() + 2 * frameWidth());
        return s;
    }

protected:
    bool eventFilter(QObject* o, QEvent* e) override
    {
        // The panel's minimum changed: the dock around this area has to hear of it.
        if (o == widget() && e->type() == QEvent::LayoutRequest)
            updateGeometry();
        return QScrollArea::eventFilter(o, e);
    }
};

} // namespace

QScrollArea* panelScrollArea(QWidget* panel, const QString& objectName)
{
    auto* scroll = new PanelScrollArea;
    scroll->setObjectName(objectName);
    scroll->setWidget(panel);
    scroll->setWidgetResizable(true);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    scroll->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOn);
    return scroll;
}

} // namespace trajecta::ui
