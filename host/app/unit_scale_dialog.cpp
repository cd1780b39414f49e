#include "unit_scale_dialog.h"

#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QSettings>
#include <QVBoxLayout>

namespace planner::app {

namespace {

const QStringList kUnitNames{"mm", "cm", "dm", "m"};


}  // namespace

UnitAndScale lastUnitAndScale() {
    UnitAndScale out;
    QSettings s(QStringLiteral("planner"), QStringLiteral("planner"));
    if (auto unit = parseLengthUnit(s.value("import/unit", "mm").toString().toStdString())) out.unit = *unit;
    const double scale = s.value("import/scale", 1.0).toDouble();
    if (scale > 0) out.scale = scale;
    return out;
}

std::optional<UnitAndScale> askUnitAndScale(QWidget* parent, const std::string& fileName,
                                            const std::optional<double>& extentUnits) {
    QDialog dialog(parent);
    dialog.setObjectName("unit-and-scale");
    dialog.setWindowTitle(QObject::tr("Unit and scale"));
    dialog.setMinimumWidth(460);
    auto* layout = new QVBoxLayout(&dialog);
    auto* intro = new QLabel(QObject::tr("%1 does not say its unit. One unit in the file is <i>scale × unit</i>.")
                                 .arg(QString::fromStdString(fileName).toHtmlEscaped()));
    intro->setWordWrap(true);
    layout->addWidget(intro);
    auto* form = new QFormLayout;
    auto* unit = new QComboBox;
    unit->setObjectName("unit");
    unit->addItems(kUnitNames);
    auto* scale = new QDoubleSpinBox;
    scale->setObjectName("scale");
    scale->setDecimals(4);
    scale->setRange(0.0001, 10000.0);
    form->addRow(QObject::tr("Unit:"), unit);
    form->addRow(QObject::tr("Scale:"), scale);
    layout->addLayout(form);
    auto* size = new QLabel;
    size->setObjectName("size");
    size->setWordWrap(true);
    layout->addWidget(size);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    layout->addWidget(buttons);
    QObject::connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
    QObject::connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);

    const UnitAndScale last = lastUnitAndScale();
    unit->setCurrentText(QString::fromStdString(unitName(last.unit)));
    scale->setValue(last.scale);
    // The size the answer gives, so twice life size is seen before the scan is drawn.
    auto preview = [&] {
        if (!extentUnits) return;
        const auto u = parseLengthUnit(unit->currentText().toStdString());
        const double mm = *extentUnits * scale->value() * lengthFactor(u.value_or(LengthUnit::Millimetre), LengthUnit::Millimetre);
        size->setText(QObject::tr("The model's largest side will be %1 mm "
                                  "(an adult head is about 230 mm tall, a bust about 450 mm wide).")
                          .arg(QString::number(mm, 'f', 0)));
    };
    QObject::connect(unit, &QComboBox::currentTextChanged, &dialog, preview);
    QObject::connect(scale, QOverload<double>::of(&QDoubleSpinBox::valueChanged), &dialog, preview);
    preview();
    unit->setFocus();
    if (dialog.exec() != QDialog::Accepted) return std::nullopt;

    UnitAndScale out;
    out.unit = parseLengthUnit(unit->currentText().toStdString()).value_or(LengthUnit::Millimetre);
    out.scale = scale->value();
    QSettings s(QStringLiteral("planner"), QStringLiteral("planner"));
    s.setValue("import/unit", unit->currentText());
    s.setValue("import/scale", out.scale);
    return out;
}

}  // namespace planner::app
