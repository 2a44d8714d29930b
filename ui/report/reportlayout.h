// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#pragma once

// The report's layout engine: flowing text, lists, tables and figures on numbered pages
// with a footer. It knows nothing of the analyses; the sections (titleblock, pedestrian,
// EDR) feed it blocks in reading order. A block that does not fit on the page starts the
// next one; headings and a table's lead-in wait for the block after them, so that neither
// ends a page alone; a long table splits between rows, repeats its header and leaves at
// least three rows on each page it spans.
//
// The same layout runs twice: once measuring (no painter) to count the pages, once drawing,
// so that every footer can say "Page n of N".

#include <QColor>
#include <QCoreApplication>
#include <QFont>
#include <QRectF>
#include <QString>
#include <QStringList>

#include <functional>
#include <memory>
#include <vector>

class QPagedPaintDevice;
class QPainter;

namespace trajecta::render {
class Figure;
}

namespace trajecta::ui {

/// A table: a header row, body rows of cells and relative column widths.
struct ReportTable {
    QStringList header;
    std::vector<QStringList> rows;
    std::vector<double> weights; ///< relative column widths; missing ones count 1
};

/// A figure painted into a rectangle of the page (device pixels).
struct ReportFigure {
    double aspect = 0.5; ///< height / width
    std::function<void(QPainter&, const QRectF&)> paint;
    /// The render-layer figures it paints (one, or the panels of a composite), so that the
    /// report's structure can be read back without its pixels.
    std::vector<std::shared_ptr<render::Figure>> parts;

    /// A figure of the render layer at its preferred aspect (its data already set).
    static ReportFigure of(std::shared_ptr<render::Figure> figure);
};

/// A figure as the layout placed it: its page (1, 2, ...), its rectangle on the page in
/// device pixels, its caption and the render-layer figures it painted.
struct PlacedFigure {
    int page = 0;
    QRectF rect;
    QString caption;
    std::vector<std::shared_ptr<render::Figure>> parts;
};

class ReportLayout {
    Q_DECLARE_TR_FUNCTIONS(trajecta::ui::ReportLayout)
public:
    /// Lays out on `device`; with `painter` null it only measures. `totalPages` is the count
    /// the footer states (that of a measuring pass).
    ReportLayout(QPagedPaintDevice* device, QPainter* painter, QString footerLeft,
                 QString footerCentre, int totalPages);

    /// The report's font: DejaVu Sans without ligatures (the PDF's text then searches and
    /// copies as typed: "flight", not "\ufb02ight").
    static QFont font(double points, bool bold = false, bool italic = false);
    /// Body text colour of warnings.
    static QColor warningColour() { return {0x90, 0x30, 0x10}; }

    double mm(double v) const { return v / 25.4 * m_dpi; }
    double pt(double v) const { return v / 72.0 * m_dpi; }
    /// Pages so far (all of them once finish() ran).
    int pages() const { return m_pageNumber; }
    /// The number of the next figure (1, 2, ...); each call takes one.
    int nextFigureNumber() { return ++m_figures; }

    void title(const QString& text);
    /// A section heading with a rule under it.
    void heading(const QString& text);
    void subheading(const QString& text);
    /// A short paragraph kept on the page of the block after it (a table's lead-in).
    void lead(const QString& text);
    void paragraph(const QString& text, const QFont& f = font(9.5), double afterPt = 4,
                   const QColor& colour = Qt::black);
    /// A list with hanging markers ("1.", "•").
    void list(const QStringList& items, bool numbered, const QColor& colour = Qt::black);
    void table(const ReportTable& t);
    /// A figure `widthFraction` of the body wide (at most 62 % of the body high), centred,
    /// framed, with its caption under it on the same page.
    void figure(const ReportFigure& fig, const QString& caption, double widthFraction = 1.0);
    void space(double points) { m_y += pt(points); }
    /// Height a table takes when it does not split (with the space after it).
    double tableHeight(const ReportTable& t) const;
    /// Keeps the next blocks, `height` together, on one page: starts a new page unless they
    /// and the headings waiting for them fit (blocks higher than a page just flow).
    void keepTogether(double height);

    /// A block of text in a monospaced font, line by line as given (tabs at 8 columns):
    /// a line too long for the body breaks at the body's width and its continuations are
    /// marked in the left gutter, so that the text itself stays as it was; the block flows
    /// over as many pages as it needs.
    void verbatim(const QString& text);

    /// Test only: every figure drawn `mm` millimetres right of its place (the golden-page
    /// test's deliberately moved figure). 0 in every real report.
    void setFigureOffset(double mm) { m_figureOffset = mm; }

    /// Ends the last page (its waiting headings and its footer).
    void finish();
    /// Every figure laid out so far, in reading order.
    const std::vector<PlacedFigure>& placedFigures() const { return m_placed; }

private:
    struct Pending {
        QString text;
        QFont font;
        double before, height, after;
        bool rule;
    };
    struct Columns {
        std::vector<double> lefts, widths;
    };

    bool drawing() const { return m_p != nullptr; }
    double textHeight(const QString& text, const QFont& f, double width) const;
    void newPage();
    /// Room for a block of `height` and the headings waiting for it: a new page when they
    /// do not fit; then the waiting headings are drawn, so that a heading never ends a page.
    void ensure(double height);
    void drawPending(const Pending& h);
    void pendHeading(const QString& text, const QFont& f, double before, double after, bool rule);
    void footer();

    Columns columns(const ReportTable& t) const;
    double rowHeight(const QStringList& cells, const QFont& f, const Columns& c) const;
    void drawRow(const QStringList& cells, const QFont& f, const Columns& c, double height,
                 QColor fill);
    /// Before which rows the table breaks, given the row heights and the header's height.
    std::vector<bool> tableBreaks(const std::vector<double>& heights, double headHeight) const;

    QPagedPaintDevice* m_device;
    QPainter* m_p;
    QString m_footerLeft, m_footerCentre;
    int m_total;
    double m_dpi = 300.0;
    QRectF m_page, m_body;
    double m_y = 0.0;
    int m_pageNumber = 1;
    int m_figures = 0;
    double m_figureOffset = 0.0; ///< mm
    std::vector<Pending> m_pending;
    std::vector<PlacedFigure> m_placed;
};

} // namespace trajecta::ui
