#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""trace_scan.py — find every cube-map value in what a traced process sent to its GL.

Issue 4, part 1: "With CUBESHIM_BACKEND=clip|spheremap|paraboloid, no cube-map enumerant,
cube-map texgen mode (REFLECTION_MAP/NORMAL_MAP) or cube-map enable ever reaches the host."

Input is `apitrace dump --verbose --color=never --multiline=false` (one call per line; --verbose
keeps glGetError and the other calls apitrace hides by default).  A call is a hit when

  * an argument names a cube-map enumerant: apitrace prints a GLenum by name, so any token
    GL_*CUBE_MAP* (targets, faces, proxy, binding, max size, seamless, arrays) or
    GL_REFLECTION_MAP / GL_NORMAL_MAP (with or without a vendor suffix);
  * an enum-carrying argument (target, cap, pname, param, params, mode, ...) holds one of those
    values as a number: apitrace prints GLint/GLfloat parameters and arrays numerically, e.g.
    `glTexGenfv(coord = GL_T, pname = GL_TEXTURE_GEN_MODE, params = &34065)`;
  * shader or program text (glShaderSource*, glProgramStringARB, ...) declares samplerCube or
    calls textureCube, or an ARB program uses the CUBE texture target.

Strings that come BACK from the GL (glGetString's extension list) are not sent and not scanned.
Hits are classified by kind: target (texture targets and faces, proxy), enable (glEnable,
glDisable, glIsEnabled and friends of a cube cap), texgen (REFLECTION_MAP/NORMAL_MAP),
query (binding, max size), seamless, shader.
"""
import argparse
import json
import re
import sys

FORBIDDEN = {
    0x8511: 'GL_NORMAL_MAP', 0x8512: 'GL_REFLECTION_MAP', 0x8513: 'GL_TEXTURE_CUBE_MAP',
    0x8514: 'GL_TEXTURE_BINDING_CUBE_MAP',
    0x8515: 'GL_TEXTURE_CUBE_MAP_POSITIVE_X', 0x8516: 'GL_TEXTURE_CUBE_MAP_NEGATIVE_X',
    0x8517: 'GL_TEXTURE_CUBE_MAP_POSITIVE_Y', 0x8518: 'GL_TEXTURE_CUBE_MAP_NEGATIVE_Y',
    0x8519: 'GL_TEXTURE_CUBE_MAP_POSITIVE_Z', 0x851A: 'GL_TEXTURE_CUBE_MAP_NEGATIVE_Z',
    0x851B: 'GL_PROXY_TEXTURE_CUBE_MAP', 0x851C: 'GL_MAX_CUBE_MAP_TEXTURE_SIZE',
    0x884F: 'GL_TEXTURE_CUBE_MAP_SEAMLESS',
    0x9009: 'GL_TEXTURE_CUBE_MAP_ARRAY', 0x900A: 'GL_TEXTURE_BINDING_CUBE_MAP_ARRAY',
    0x900B: 'GL_PROXY_TEXTURE_CUBE_MAP_ARRAY',
}

NAME_RE = re.compile(r'\bGL_[A-Z0-9_]*CUBE_MAP[A-Z0-9_]*\b'
                     r'|\bGL_(?:REFLECTION|NORMAL)_MAP(?:_ARB|_EXT|_NV|_OES)?\b')
# Arguments that carry enums (or arrays of them) in the GL API.  Sizes, counts, offsets,
# coordinates and names are not among them, so a vertex count of 34067 is not a hit.
ENUM_ARGS = {'target', 'textarget', 'cap', 'pname', 'param', 'params', 'mode', 'array',
             'internalformat', 'internalFormat', 'format', 'value', 'face', 'coord'}
NUMBER_RE = re.compile(r'(?<![\w.#x])-?\d+(?:\.\d+)?(?:[eE][-+]?\d+)?(?![\w.])')
SHADER_FUNCS = re.compile(r'^gl(ShaderSource|CreateShaderProgram|ProgramString|CompileShaderInclude)')
SHADER_WORDS = re.compile(r'\b(samplerCube\w*|textureCube\w*|isamplerCube|usamplerCube)\b')
ARBPROG_CUBE = re.compile(r'\bCUBE\b')
CALL_RE = re.compile(r'^(\d+) (\w+)\((.*)\)(?: = (.*))?$')
MAKE_CURRENT = re.compile(r'^(egl|glX|OSMesa)Make(Context)?Current')
ENABLE_FUNCS = re.compile(r'^gl(Enable|Disable|IsEnabled)(i|Indexed|IndexedEXT|ClientState)?$')


def split_args(s):
    """Top-level `name = value` pairs of an apitrace argument list (quotes, {}, () nest)."""
    out, depth, cur, quote, esc = [], 0, [], False, False
    for ch in s:
        if quote:
            cur.append(ch)
            if esc:
                esc = False
            elif ch == '\\':
                esc = True
            elif ch == '"':
                quote = False
            continue
        if ch == '"':
            quote = True
        elif ch in '{([':
            depth += 1
        elif ch in '})]':
            depth -= 1
        elif ch == ',' and depth == 0:
            out.append(''.join(cur).strip())
            cur = []
            continue
        cur.append(ch)
    if ''.join(cur).strip():
        out.append(''.join(cur).strip())
    pairs = []
    for a in out:
        name, sep, value = a.partition(' = ')
        pairs.append((name.strip(), value) if sep else ('', a))
    return pairs


STRING_RE = re.compile(r'"(?:[^"\\]|\\.)*"')


def numbers_outside_strings(value):
    if value.startswith('blob(') or value.startswith('0x'):
        return []
    bare = STRING_RE.sub('""', value)
    bare = re.sub(r'0x[0-9a-fA-F]+', '', bare)            # pointers, hex handles
    return [float(t) for t in NUMBER_RE.findall(bare)]


def kind_of(func, name):
    if ENABLE_FUNCS.match(func):
        return 'enable'
    if 'REFLECTION_MAP' in name or 'NORMAL_MAP' in name:
        return 'texgen'
    if 'SEAMLESS' in name:
        return 'seamless'
    if 'BINDING' in name or 'MAX_' in name:
        return 'query'
    return 'target'


def scan_call(func, args):
    """The hits of one call: list of (kind, argument, what)."""
    hits = []
    for name, value in split_args(args):
        bare = STRING_RE.sub('""', value)
        for m in NAME_RE.finditer(bare):
            hits.append((kind_of(func, m.group(0)), name, m.group(0)))
        if name in ENUM_ARGS:
            for x in numbers_outside_strings(value):
                if x == int(x) and int(x) in FORBIDDEN:
                    e = FORBIDDEN[int(x)]
                    hits.append((kind_of(func, e), name, '%s as the number %d' % (e, int(x))))
        if SHADER_FUNCS.match(func):
            for s in STRING_RE.findall(value):
                for m in SHADER_WORDS.finditer(s):
                    hits.append(('shader', name, m.group(0) + ' in shader text'))
                if func.startswith('glProgramString') and ARBPROG_CUBE.search(s):
                    hits.append(('shader', name, 'CUBE target in ARB program text'))
    return hits


def parse_calls(lines):
    """(call number, function, argument text) of every call line of a dump."""
    calls = []
    for line in lines:
        m = CALL_RE.match(line.rstrip('\n'))
        if m:
            calls.append((int(m.group(1)), m.group(2), m.group(3), line.strip()))
    return calls


def probe_windows(calls, cap=200):
    """Index ranges [lo, hi) of the layer's probe of each new context (src/layer/probe.c):
    right after a MakeCurrent it reads GL_RENDERER first and ends with the extension list
    (the glGetStringi run, or glGetString(GL_EXTENSIONS)) and the glGetError calls after it.
    Used to label hits for the report, never to excuse them."""
    windows, i, n = [], 0, len(calls)
    while i < n:
        if not MAKE_CURRENT.match(calls[i][1]):
            i += 1
            continue
        j = i + 1
        while j < n and calls[j][1].endswith(('GetProcAddress', 'GetProcAddressARB')):
            j += 1
        if j >= n or not (calls[j][1] == 'glGetString' and 'GL_RENDERER' in calls[j][2]):
            i = j
            continue
        k, end, budget = j, None, cap
        while k < n and budget > 0 and end is None and not MAKE_CURRENT.match(calls[k][1]):
            f, args = calls[k][1], calls[k][2]
            if f == 'glGetStringi' or (f == 'glGetString' and 'GL_EXTENSIONS' in args):
                k += 1
                while k < n and calls[k][1] == 'glGetStringi':
                    k += 1
                while k < n and calls[k][1] == 'glGetError':
                    k += 1
                end = k
            else:
                k += 1
                budget -= 1
        if end is not None:
            windows.append((i + 1, end))
        i = max(j, end or j)
    return windows


def scan_calls(calls):
    """Every hit of a parsed dump, labelled probe=True inside a probe window."""
    inside = [False] * len(calls)
    for lo, hi in probe_windows(calls):
        for k in range(lo, hi):
            inside[k] = True
    hits = []
    for idx, (no, func, args, line) in enumerate(calls):
        for kind, arg, what in scan_call(func, args):
            hits.append({'call': no, 'func': func, 'kind': kind, 'arg': arg, 'what': what,
                         'probe': inside[idx], 'line': line[:300]})
    return hits


def scan_file(path):
    """(hits, number of calls) of one dump file."""
    with open(path, encoding='utf-8', errors='replace') as f:
        calls = parse_calls(f)
    return scan_calls(calls), len(calls)


def summary(hits):
    by = {}
    for h in hits:
        by[h['kind']] = by.get(h['kind'], 0) + 1
    return by


def main():
    ap = argparse.ArgumentParser(description='scan an apitrace dump for cube-map values')
    ap.add_argument('dump', nargs='+')
    ap.add_argument('--json', help='write the hits to this file')
    ap.add_argument('--show', type=int, default=20, help='hits to print per file')
    a = ap.parse_args()
    total = []
    for d in a.dump:
        hits, calls = scan_file(d)
        print('%s: %d calls, %d hits %s' % (d, calls, len(hits), summary(hits)))
        for h in hits[:a.show]:
            print('  %s%s' % ('[probe] ' if h['probe'] else '', h['line']))
        total += [dict(h, file=d) for h in hits]
    if a.json:
        with open(a.json, 'w') as f:
            json.dump(total, f, indent=1)
    return 1 if total else 0


if __name__ == '__main__':
    sys.exit(main())
