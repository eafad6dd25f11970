#include "app/cli/command_streams.h"

#include <cstdlib>

namespace rigscope::cli {

namespace {

// Per thread: the worker threads of a batch each capture their own file's output.
thread_local std::FILE* t_out = nullptr;
thread_local std::FILE* t_err = nullptr;

} // namespace

std::FILE* commandOut()
{
    return t_out ? t_out : stdout;
}

std::FILE* commandErr()
{
    return t_err ? t_err : stderr;
}

CapturedOutput::CapturedOutput()
{
    m_out.stream = open_memstream(&m_out.data, &m_out.size);
    m_err.stream = open_memstream(&m_err.data, &m_err.size);
    t_out = m_out.stream;
    t_err = m_err.stream;
}

CapturedOutput::~CapturedOutput()
{
    t_out = nullptr;
    t_err = nullptr;
    for (Buffer* buffer : {&m_out, &m_err}) {
        if (buffer->stream)
            std::fclose(buffer->stream);
        std::free(buffer->data); // open_memstream's buffer belongs to the caller after fclose
    }
}

QByteArray CapturedOutput::contents(const Buffer& buffer)
{
    if (!buffer.stream)
        return {};
    std::fflush(buffer.stream); // makes data/size describe everything written so far
    return QByteArray(buffer.data, qsizetype(buffer.size));
}

QByteArray CapturedOutput::out() const
{
    return contents(m_out);
}

QByteArray CapturedOutput::err() const
{
    return contents(m_err);
}

} // namespace rigscope::cli
