#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""test_rules.py — the harness's own rules on hand-made transcripts (difftest.py): each rule
must fire where the README says and nowhere else.

    test_rules.py [--exe EXE]      # with EXE: also the rules that need the program

Exit 0 when every check holds, 1 otherwise."""
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import difftest as dt  # noqa: E402

failures = []


def check(name, got, want):
    ok = got == want
    print('%s %s: %r%s' % ('ok  ' if ok else 'FAIL', name, got, '' if ok else ' (want %r)' % want))
    if not ok:
        failures.append(name)


def seq(*ops, seed=1):
    """A complete transcript of op lines 'OP ARGS | RESULT'."""
    text = 'S %d\n' % seed + ''.join('%d %s\n' % (k, o) for k, o in enumerate(ops)) + 'E %d\n' % seed
    return dt.parse_transcript(text)[seed]


def classified(raw, other, native, b_is_native=False):
    where, _ = dt.first_divergence(raw, other)
    return dt.classify(where, raw, other, native, None, b_is_native)


def test_d6():
    """D6: Mesa's GetTexLevelParameterfv writes an uninitialised value when it fails."""
    q = 'GetTexLevelParameterfv GL_TEXTURE_CUBE_MAP_POSITIVE_Y 0 0x1234'
    raw = seq(q + ' | e=INVALID_ENUM v=48')
    spec = seq(q + ' | e=INVALID_ENUM v=')
    check('D6: raw wrote a value on the error, native and B wrote nothing',
          classified(raw, spec, spec), 'host-deviation:D6')
    check('D6: B = native', classified(raw, spec, spec, b_is_native=True), 'host-deviation:D6')
    other = seq(q + ' | e=INVALID_ENUM v=21')
    check('D6 excuses no backend that writes a value itself', classified(raw, other, spec),
          'three-way')
    check('D6 excuses no backend whose value native does not share',
          classified(raw, spec, raw), 'backend')
    ok_raw = seq('GetTexLevelParameterfv GL_TEXTURE_CUBE_MAP_POSITIVE_Y 0 GL_TEXTURE_WIDTH | e=0 v=8')
    ok_oth = seq('GetTexLevelParameterfv GL_TEXTURE_CUBE_MAP_POSITIVE_Y 0 GL_TEXTURE_WIDTH | e=0 v=')
    check('D6 needs the error: a successful query that writes nothing is a failure',
          classified(ok_raw, ok_oth, ok_oth), 'layer')
    e_raw = seq(q + ' | e=INVALID_ENUM v=48')
    e_oth = seq(q + ' | e=INVALID_VALUE v=')
    check('D6 needs the same error', classified(e_raw, e_oth, e_oth), 'layer')
    iv = 'GetTexLevelParameteriv GL_TEXTURE_CUBE_MAP_POSITIVE_Y 0 0x1234'
    check('D6 is the fv query only (the iv form writes nothing on Mesa)',
          classified(seq(iv + ' | e=INVALID_ENUM v=48'), seq(iv + ' | e=INVALID_ENUM v='),
                     seq(iv + ' | e=INVALID_ENUM v=')), 'layer')


def main():
    test_d6()
    print('%d checks failed' % len(failures) if failures else 'PASS')
    return 1 if failures else 0


if __name__ == '__main__':
    sys.exit(main())
