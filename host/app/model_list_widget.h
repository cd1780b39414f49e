#pragma once
// The model list: visibility (check box), colour, opacity, rename (edit in place), export,
// delete. Edits go straight to the store (main thread), which tells the view.
#include <QTreeWidget>

#include "planner/host/model_store.h"

namespace planner::app {

class ModelListWidget : public QTreeWidget {
    Q_OBJECT
public:
    explicit ModelListWidget(host::ModelStore& store, QWidget* parent = nullptr);
    void syncModel(const std::string& id);  // after the store changed `id`
    std::string currentModelId() const;

signals:
    void exportRequested(const QString& modelId);

private:
    QTreeWidgetItem* itemFor(const std::string& id) const;
    void onItemChanged(QTreeWidgetItem* item, int column);
    void showMenu(const QPoint& at);

    host::ModelStore& store_;
    bool syncing_ = false;
};

}  // namespace planner::app
