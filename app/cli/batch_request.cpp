#include "app/cli/batch_request.h"

#include "app/cli/cli_command.h"
#include "app/cli/cli_output.h"
#include "app/cli/command_streams.h"

#include "core/io/gltf_document.h"
#include "core/output/output_naming.h"

#include <QDir>
#include <QDirIterator>
#include <QFileInfo>

#include <algorithm>

namespace rigscope::cli {

namespace {

const QString kJobs = QStringLiteral("jobs");
const QString kOutputDir = QStringLiteral("output-dir");

// "-o" for one-letter names, "--name" otherwise, as QCommandLineParser spells them in its help.
QString spell(const QString& name)
{
    return (name.size() == 1 ? QStringLiteral("-") : QStringLiteral("--")) + name;
}

bool isModelFile(const QString& path)
{
    const QString suffix = QFileInfo(path).suffix().toLower();
    return suffix == QLatin1String("gltf") || suffix == QLatin1String("glb");
}

// Every .gltf/.glb below `folder`, sorted so that a batch's order does not depend on the file system.
QStringList modelFilesIn(const QString& folder)
{
    QStringList found;
    QDirIterator it(folder, QDir::Files | QDir::Hidden | QDir::NoDotAndDotDot, QDirIterator::Subdirectories);
    while (it.hasNext()) {
        const QString path = it.next();
        if (isModelFile(path))
            found.append(path);
    }
    std::sort(found.begin(), found.end());
    return found;
}

struct BatchInput {
    QString path;    // as found or given
    QString below;   // its path below the folder argument, or its file name (core/output/output_naming.h)
    QString folder;  // its folder, resolved: where the files it references can be
    QString problem; // a folder argument without any model file
};

// The files of the run in input order: folders expanded (each file with its path below the folder), files
// given directly as they are.
std::vector<BatchInput> expandInputs(const QStringList& arguments)
{
    std::vector<BatchInput> inputs;
    for (const QString& argument : arguments) {
        if (!QFileInfo(argument).isDir()) {
            inputs.push_back({argument, QFileInfo(argument).fileName(), QFileInfo(argument).absolutePath(), {}});
            continue;
        }
        const QStringList found = modelFilesIn(argument);
        if (found.isEmpty())
            inputs.push_back(
                {argument, {}, {}, QStringLiteral("%1: no .gltf or .glb file in this folder").arg(argument)});
        const QDir base(QFileInfo(argument).absoluteFilePath());
        for (const QString& path : found) {
            const QFileInfo info(path);
            inputs.push_back({path, base.relativeFilePath(info.absoluteFilePath()), info.absolutePath(), {}});
        }
    }
    return inputs;
}

// An output that already exists may be a buffer or an image of another input, which can only lie in (or below)
// that input's folder: those inputs are read now, so that their files are protected before any run writes.
// Outputs in a fresh folder, the usual case, read nothing here.
void protectReferencedFiles(const std::vector<BatchInput>& inputs, const std::vector<std::string>& outputs,
                            std::vector<ProtectedInputPtr>& protectedInputs)
{
    std::vector<bool> read(inputs.size(), false);
    for (const std::string& output : outputs) {
        const QFileInfo info(QString::fromStdString(output));
        if (!info.exists())
            continue;
        const QString resolved = info.canonicalFilePath();
        for (std::size_t i = 0; i < inputs.size(); ++i) {
            const QString folder = QFileInfo(inputs[i].folder).canonicalFilePath() + QLatin1Char('/');
            if (read[i] || !inputs[i].problem.isEmpty() || !resolved.startsWith(folder))
                continue;
            read[i] = true;
            if (Result<GltfDocument> document = readGltfDocument(inputs[i].path.toStdString()); document)
                protectedInputs.push_back(document->protection);
        }
    }
}

const QStringList* outputNamesOf(const BatchCommand& command, const QString& name)
{
    for (const QStringList& names : command.outputOptions)
        if (names.contains(name))
            return &names;
    return nullptr;
}

} // namespace

QSet<QString> optionsTakingValue(const BatchCommand& command, QSet<QString>* allOptions)
{
    QByteArray help;
    {
        CapturedOutput capture;
        command.run({QStringLiteral("--help")});
        help = capture.out();
    }
    // QCommandLineParser lists each option as "  -o, --output <OUT>  Description": names, then the value
    // name in angle brackets for options that take one, then two spaces before the description.
    QSet<QString> withValue;
    for (const QString& line : QString::fromUtf8(help).split(QLatin1Char('\n'))) {
        const QString entry = line.trimmed();
        if (!line.startsWith(QLatin1Char(' ')) || !entry.startsWith(QLatin1Char('-')))
            continue;
        const QString head = entry.section(QStringLiteral("  "), 0, 0);
        const bool takesValue = head.contains(QLatin1Char('<'));
        for (QString name : head.section(QLatin1Char('<'), 0, 0).split(QLatin1Char(','), Qt::SkipEmptyParts)) {
            name = name.trimmed();
            while (name.startsWith(QLatin1Char('-')))
                name.remove(0, 1);
            if (name.isEmpty())
                continue;
            if (allOptions)
                allOptions->insert(name);
            if (takesValue)
                withValue.insert(name);
        }
    }
    return withValue;
}

int readBatchRequest(const BatchCommand& command, const QStringList& arguments, BatchRequest& request)
{
    QSet<QString> known;
    const QSet<QString> withValue = optionsTakingValue(command, &known);
    for (qsizetype i = 0; i < arguments.size(); ++i) {
        const QString& argument = arguments[i];
        if (argument == QLatin1String("--")) {
            request.inputs += arguments.mid(i + 1);
            break;
        }
        if (!argument.startsWith(QLatin1Char('-')) || argument == QLatin1String("-")) {
            request.inputs.append(argument);
            continue;
        }
        const QString spelled = argument.section(QLatin1Char('='), 0, 0);
        QString name = spelled;
        while (name.startsWith(QLatin1Char('-')))
            name.remove(0, 1);
        const bool batchOption = name == kJobs || name == kOutputDir;
        if (!batchOption && !known.contains(name)) {
            printError(
                QStringLiteral("%1: unknown option '%2' (try 'rigscope-cli %1 --help')").arg(command.name, name));
            return ExitUsage;
        }
        const bool inlineValue = argument.contains(QLatin1Char('='));
        QString value;
        if (batchOption || withValue.contains(name)) {
            if (!inlineValue && i + 1 >= arguments.size()) {
                printError(QStringLiteral("%1: %2 needs a value").arg(command.name, spelled));
                return ExitUsage;
            }
            value = inlineValue ? argument.section(QLatin1Char('='), 1) : arguments[++i];
        }
        if (name == kJobs) {
            bool ok = false;
            request.jobs = value.toInt(&ok);
            if (!ok || request.jobs < 1 || request.jobs > 1024) {
                printError(QStringLiteral("%1: --jobs '%2' is not a count from 1 to 1024").arg(command.name, value));
                return ExitUsage;
            }
        } else if (name == kOutputDir) {
            if (value.isEmpty()) {
                printError(QStringLiteral("%1: --output-dir needs a folder").arg(command.name));
                return ExitUsage;
            }
            request.outputDir = value;
        } else if (outputNamesOf(command, name)) {
            request.outputs.append({name, value});
        } else {
            request.help = request.help || name == QLatin1String("h") || name == QLatin1String("help");
            request.json = request.json || name == QLatin1String("json");
            request.commandOptions.append(spelled);
            if (withValue.contains(name))
                request.commandOptions.append(value);
        }
    }
    return -1;
}

QStringList singleRunArguments(const BatchRequest& request)
{
    QStringList arguments = request.commandOptions;
    for (const OutputOption& output : request.outputs)
        arguments << spell(output.name) << output.value;
    arguments << QStringLiteral("--") << request.inputs;
    return arguments;
}

int planBatch(const BatchCommand& command, const BatchRequest& request, QList<BatchFile>& files,
              std::vector<ProtectedInputPtr>& protectedInputs)
{
    const bool writes = !request.outputs.isEmpty() || (command.firstOutputImplied && !request.outputDir.isEmpty());
    if (!request.outputs.isEmpty() && request.outputDir.isEmpty()) {
        printError(QStringLiteral("%1: with several files, name an --output-dir DIR for %2")
                       .arg(command.name, spell(request.outputs.front().name)));
        return ExitUsage;
    }
    if (!request.outputDir.isEmpty() && !writes) {
        printError(command.outputOptions.isEmpty()
                       ? QStringLiteral("%1: writes no files; --output-dir is for map and optimize").arg(command.name)
                       : QStringLiteral("%1: --output-dir needs an output option (see --help)").arg(command.name));
        return ExitUsage;
    }
    QList<OutputOption> outputs = request.outputs;
    if (command.firstOutputImplied && outputs.isEmpty() && !request.outputDir.isEmpty())
        outputs.append({command.outputOptions.front().front(), QString()});

    const std::vector<BatchInput> inputs = expandInputs(request.inputs);
    std::vector<PlannedOutput> planned;
    for (const BatchInput& input : inputs) {
        if (!input.problem.isEmpty())
            continue;
        for (const OutputOption& output : outputs) {
            const QString suffix =
                output.value.isEmpty() ? QFileInfo(input.path).suffix() : QFileInfo(output.value).suffix();
            if (suffix.isEmpty()) {
                printError(QStringLiteral("%1: --%2 '%3' has no extension; in a batch it gives the extension of "
                                          "the written files (e.g. --%2 .%4)")
                               .arg(command.name, output.name, output.value,
                                    output.name == QLatin1String("export-profile") ? QStringLiteral("json")
                                                                                   : QStringLiteral("glb")));
                return ExitUsage;
            }
            planned.push_back({input.path.toStdString(), input.below.toStdString(), suffix.toStdString()});
        }
    }
    const Result<std::vector<std::string>> paths = planOutputPaths(request.outputDir.toStdString(), planned);
    if (!paths) {
        printError(command.name + QStringLiteral(": ") + QString::fromStdString(paths.error().toString()));
        return ExitUsage;
    }

    // No output may replace any input of the run, nor a file one references: all are protected before the
    // first file runs, and every output is checked before anything is written.
    for (const BatchInput& input : inputs)
        if (input.problem.isEmpty())
            protectedInputs.push_back(protectInputFile(input.path.toStdString()));
    protectReferencedFiles(inputs, *paths, protectedInputs);
    for (std::size_t i = 0; i < paths->size(); ++i) {
        if (Result<void> allowed = checkOutputDestination((*paths)[i]); !allowed) {
            printError(QStringLiteral("%1: %2 (the output of %3)")
                           .arg(command.name, QString::fromStdString(allowed.error().toString()),
                                QString::fromStdString(planned[i].input)));
            return ExitUsage;
        }
    }

    QSet<QString> folders; // created once the plan is known to be valid
    std::size_t next = 0;
    for (const BatchInput& input : inputs) {
        BatchFile file{input.path, {}, input.problem};
        if (input.problem.isEmpty()) {
            file.arguments = request.commandOptions;
            for (const OutputOption& output : outputs) {
                const QString target = QString::fromStdString((*paths)[next++]);
                folders.insert(QFileInfo(target).path());
                file.arguments << spell(output.name) << target;
            }
            file.arguments << QStringLiteral("--") << input.path;
        }
        files.append(file);
    }
    for (const QString& folder : folders)
        QDir().mkpath(folder); // a failure surfaces as the command's own write error, per file
    return -1;
}

} // namespace rigscope::cli
