// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "views/figureview.h"

#include <QContextMenuEvent>
#include <QEvent>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QImage>
#include <QMenu>
#include <QMessageBox>
#include <QPainter>
#include <QPdfWriter>
#include <QSvgGenerator>

namespace trajecta::ui {

FigureView::FigureView(std::unique_ptr<render::Figure> figure, QWidget* parent)
    : QWidget(parent), m_figure(std::move(figure))
{
    // The figure paints every pixel: no background fill first.
    setAttribute(Qt::WA_OpaquePaintEvent);
    setMouseTracking(true);
    setMinimumSize(320, 240);
    m_figure->setStyle(render::FigureStyle::screen(palette(), font()));
}

FigureView::~FigureView() = default;

void FigureView::layoutFigure()
{
    // The resolution a painter on this widget will have, so that mappings match the paint.
    m_figure->setSize(size(), logicalDpiY() / 72.0);
}

void FigureView::setReferenceMarks(std::vector<render::ReferenceMark> marks)
{
    if (marks == m_figure->referenceMarks())
        return;
    m_figure->setReferenceMarks(std::move(marks));
    update();
}

void FigureView::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    m_figure->paint(&p, rect());
}

const render::Figure* FigureView::shownFigure() const
{
    const render::Figure* other = replacementFigure();
    return other ? other : m_figure.get();
}

bool FigureView::exportFigure(const QString& path, QString* error)
{
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (suffix != QLatin1String("png") && suffix != QLatin1String("svg") &&
        suffix != QLatin1String("pdf")) {
        if (error)
            *error = tr("%1: a figure is exported as .png, .svg or .pdf.").arg(path);
        return false;
    }
    {
        // The writers below do not all say why they fail: find out first.
        QFile probe(path);
        if (!probe.open(QIODevice::WriteOnly)) {
            if (error)
                *error = tr("Cannot write %1: %2").arg(path, probe.errorString());
            return false;
        }
    }
    // The figure on screen, whichever it is.
    render::Figure* figure = replacementFigure();
    if (!figure)
        figure = m_figure.get();
    figure->setStyle(render::FigureStyle::print());
    const QSize px = size().expandedTo(QSize(320, 240));
    const QSizeF points = QSizeF(px) * (72.0 / logicalDpiX());
    bool ok = true;
    if (suffix == QLatin1String("png")) {
        // Twice the screen's pixels at 192 dpi: sharp in a document, text at its size.
        QImage image(px * 2, QImage::Format_ARGB32);
        const int dotsPerMeter = qRound(2.0 * logicalDpiX() / 0.0254);
        image.setDotsPerMeterX(dotsPerMeter);
        image.setDotsPerMeterY(dotsPerMeter);
        image.fill(Qt::white);
        {
            QPainter p(&image);
            figure->paint(&p, QRectF(QPointF(), QSizeF(image.size())));
        }
        ok = image.save(path, "PNG");
    } else if (suffix == QLatin1String("svg")) {
        QSvgGenerator svg;
        svg.setFileName(path);
        svg.setSize(px);
        svg.setViewBox(QRect(QPoint(), px));
        svg.setResolution(logicalDpiX());
        svg.setTitle(accessibleName());
        QPainter p;
        ok = p.begin(&svg);
        if (ok)
            figure->paint(&p, QRectF(QPointF(), QSizeF(px)));
    } else {
        QPdfWriter pdf(path);
        pdf.setPageSize(QPageSize(points, QPageSize::Point));
        pdf.setPageMargins(QMarginsF());
        pdf.setResolution(300);
        pdf.setTitle(accessibleName());
        QPainter p;
        ok = p.begin(&pdf);
        if (ok)
            figure->paint(&p, QRectF(0, 0, pdf.width(), pdf.height()));
    }
    figure->setStyle(render::FigureStyle::screen(palette(), font()));
    update();
    if (!ok && error)
        *error = tr("Could not write the figure to %1.").arg(path);
    return ok;
}

void FigureView::exportFigureInteractively()
{
    QString selected;
    QString path = QFileDialog::getSaveFileName(
        this, tr("Export Figure"), accessibleName() + QStringLiteral(".png"),
        tr("PNG image (*.png);;SVG drawing (*.svg);;PDF document (*.pdf)"), &selected);
    if (path.isEmpty())
        return;
    if (QFileInfo(path).suffix().isEmpty())
        path += selected.contains(QLatin1String("svg"))   ? QStringLiteral(".svg")
                : selected.contains(QLatin1String("pdf")) ? QStringLiteral(".pdf")
                                                          : QStringLiteral(".png");
    QString error;
    if (!exportFigure(path, &error))
        QMessageBox::warning(this, tr("Export Figure"), error);
}

void FigureView::contextMenuEvent(QContextMenuEvent* e)
{
    QMenu menu(this);
    menu.addAction(tr("Export Figure as PNG, SVG or PDF\u2026"), this,
                   &FigureView::exportFigureInteractively);
    menu.exec(e->globalPos());
}

void FigureView::changeEvent(QEvent* e)
{
    if (e->type() == QEvent::PaletteChange || e->type() == QEvent::FontChange ||
        e->type() == QEvent::StyleChange) {
        m_figure->setStyle(render::FigureStyle::screen(palette(), font()));
        update();
    }
    QWidget::changeEvent(e);
}

} // namespace trajecta::ui
