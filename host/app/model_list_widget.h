#pragma once
// The model list: visibility (check box), colour, opacity, rename (edit in place), export,
// delete (asked first). Edits go straight to the store (main thread), which tells the view.
// The model the active module works on is shown in bold with a mark.
#include <QTreeWidget>

#include "planner/host/model_store.h"

namespace planner::app {

class ModelListWidget : public QTreeWidget {
    Q_OBJECT
public:
    explicit ModelListWidget(host::ModelStore& store, QWidget* parent = nullptr);
    void syncModel(const std::string& id);  // after the store changed `id`
    std::string currentModelId() const;
    // The model the module draws its overlay on (empty: none).
    void markModuleModel(const std::string& id);
    // Asks "Delete model?" and removes it if the answer is yes.
    void confirmAndDelete(const std::string& id);

signals:
    void exportRequested(const QString& modelId);

private:
    QTreeWidgetItem* itemFor(const std::string& id) const;
    void onItemChanged(QTreeWidgetItem* item, int column);
    void showMenu(const QPoint& at);
    void keyPressEvent(QKeyEvent* event) override;  // Delete: the current model (asked first)

    host::ModelStore& store_;
    bool syncing_ = false;
    std::string moduleModel_;
};

}  // namespace planner::app
