#include "ui/plan_saving.h"

#include "io/input_error.h"
#include "io/plan_file.h"

namespace dovetail {

std::string windowTitle(const std::string& path, bool modified) {
    return "Dovetail - " + (path.empty() ? std::string("(no plan)") : path) + (modified ? "*" : "");
}

std::string saveDocument(Document& document, const std::string& path) {
    if (path.empty()) return "no file name given";
    try {
        savePlanFile(document.scene(), path);
    } catch (const InputError& error) {
        return error.what();
    } catch (const std::exception& error) {
        return path + ": " + error.what();
    }
    document.markSaved();
    return {};
}

}  // namespace dovetail
