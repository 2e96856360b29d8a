# SPDX-License-Identifier: MIT
"""backend_log.py — what the CUBESHIM_LOG=1 lines of a run say about the backend that ran.

DESIGN.md's contract: one line per context, `cubeshim: backend=NAME host="..." version="..."`.
Shared by tests/piglit-clip and tests/trace (both must SKIP, never pass, when the backend they
ask for is not built and the layer fell back to another one).
"""
import re

LOG_RE = re.compile(r'^cubeshim: backend=(\S+) ')
ERROR_PREFIX = 'cubeshim: error:'


def backends(stderr_text):
    """The backend named by each log line, in order."""
    return [m.group(1) for m in map(LOG_RE.match, stderr_text.splitlines()) if m]


def errors(stderr_text):
    """Every `cubeshim: error:` line."""
    return [l for l in stderr_text.splitlines() if l.startswith(ERROR_PREFIX)]


def verdict(stderr_text, wanted):
    """(status, reason): status 'ok' when every context ran `wanted`, 'skip' when the layer
    fell back to another backend (the wanted one is not built, or cannot run here), 'fail'
    when no log line was printed at all (the layer never saw the context)."""
    seen = backends(stderr_text)
    if not seen:
        return 'fail', 'no "cubeshim: backend=" line: the layer did not see the context'
    other = sorted(set(b for b in seen if b != wanted))
    if other:
        why = [l for l in errors(stderr_text) if wanted in l]
        return 'skip', ('asked for backend %s, the layer ran %s%s' %
                        (wanted, ','.join(other), (': ' + why[0]) if why else ''))
    return 'ok', '%d context(s) on backend %s' % (len(seen), wanted)
