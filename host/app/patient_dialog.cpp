#include "patient_dialog.h"

#include <QDate>
#include <QDialog>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QVBoxLayout>

namespace planner::app {

std::optional<session::PatientFields> askPatientFields(QWidget* parent, const session::PatientFields& current) {
    QDialog dialog(parent);
    dialog.setObjectName("patient-details");
    dialog.setWindowTitle(QObject::tr("Patient details"));
    dialog.setMinimumWidth(420);
    auto* layout = new QVBoxLayout(&dialog);
    auto* form = new QFormLayout;
    auto field = [&](const char* name, const std::string& value, const QString& placeholder, const QString& tip) {
        auto* edit = new QLineEdit(QString::fromStdString(value));
        edit->setObjectName(name);
        edit->setPlaceholderText(placeholder);
        edit->setToolTip(tip);
        return edit;
    };
    auto* name = field("name", current.name, QObject::tr("Family name, given names"), QObject::tr("The patient's name, as on the report"));
    auto* id = field("id", current.id, QObject::tr("The clinic's patient number"), QObject::tr("The patient's ID in your records"));
    auto* birth = field("date-of-birth", current.dateOfBirth, QObject::tr("YYYY-MM-DD"), QObject::tr("Date of birth"));
    auto* date = field("session-date", current.sessionDate.empty() ? QDate::currentDate().toString(Qt::ISODate).toStdString()
                                                                   : current.sessionDate,
                       QObject::tr("YYYY-MM-DD"), QObject::tr("The date of this planning session"));
    form->addRow(QObject::tr("&Name:"), name);
    form->addRow(QObject::tr("Patient &ID:"), id);
    form->addRow(QObject::tr("Date of &birth:"), birth);
    form->addRow(QObject::tr("Session &date:"), date);
    layout->addLayout(form);
    auto* privacy = new QLabel(QObject::tr("Kept in the session file and printed on the report; never sent anywhere."));
    privacy->setWordWrap(true);
    privacy->setStyleSheet("color: palette(mid)");
    layout->addWidget(privacy);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    layout->addWidget(buttons);
    QObject::connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
    QObject::connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    name->setFocus();
    if (dialog.exec() != QDialog::Accepted) return std::nullopt;
    auto text = [](const QLineEdit* e) { return e->text().trimmed().toStdString(); };
    return session::PatientFields{text(name), text(id), text(birth), text(date)};
}

}  // namespace planner::app
