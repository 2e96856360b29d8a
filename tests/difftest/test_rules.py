#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""test_rules.py — the harness's own rules on hand-made transcripts (difftest.py): each rule
must fire where the README says and nowhere else.

    test_rules.py [--exe EXE [--launcher L]]   # with EXE: also the rules that need the program;
                                               # with L (build/cubeshim): those that need a backend

Exit 0 when every check holds, 1 otherwise."""
import os
import re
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



def check_rule(runner, rule, raw, text, kind, again, what, moved, drew='the raw host drew',
               also=()):
    """The checks of a re-run rule (the Judge method `rule`: d14, d15, ...) on an image
    divergence of class `kind` (and of each class in `also`) between the raw run `raw` of
    `text` and a backend run: it excuses a backend that draws `again`, the re-run's picture
    (`what` it is), and neither one that draws what the raw host drew nor `moved`."""
    judge = dt.Judge(runner, 'clip')
    mask = judge.aux('raw', [('text', text)], ['--mask'])[0].image

    def cls(other, kind=kind):
        out = [(kind, 'image', '')]
        getattr(judge, rule)(out, [raw], [other], {0: (mask, mask)})
        return out[0][0]
    name = rule.upper()
    check('%s: the backend draws %s' % (name, what), cls(again), 'host-deviation:' + name)
    for k in also:
        check('%s: class %s too' % (name, k), cls(again, k), 'host-deviation:' + name)
    check('%s excuses no backend that draws what %s' % (name, drew), cls(raw), kind)
    check('%s excuses no other difference' % name, cls(moved), kind)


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


def test_d5_bad_in_begin():
    """D5: a BadInBegin that itself brings the list's new attribute (glNormal3f after a glRect's
    glVertex2f): its forbidden call is the command after it, inside the op."""
    lines = ['NewList 1 GL_COMPILE_AND_EXECUTE | e=0', 'Rect -0.2 -0.8 0.6 0.3 | e=0']
    raw = seq(*lines, 'BadInBegin ActiveTexture | e=0 v=')
    spec = seq(*lines, 'BadInBegin ActiveTexture | e=INVALID_OPERATION v=')
    check('D5: BadInBegin bringing a normal after a glRect', classified(raw, spec, raw),
          'host-deviation:D5')
    plain = ['NewList 1 GL_COMPILE_AND_EXECUTE | e=0']
    check('D5 needs the new attribute: a BadInBegin first in its list',
          classified(seq(*plain, 'BadInBegin ActiveTexture | e=0 v='),
                     seq(*plain, 'BadInBegin ActiveTexture | e=INVALID_OPERATION v='),
                     seq(*plain, 'BadInBegin ActiveTexture | e=0 v=')), 'backend')


def with_notes(s, notes):
    s.notes = list(notes)
    return s


def test_d7():
    """D7: a GetTexImage the native run's notes mark as an image Mesa may have lost."""
    q = 'GetTexImage GL_TEXTURE_CUBE_MAP_NEGATIVE_X 1 GL_RGBA GL_UNSIGNED_BYTE'
    spec = seq(q + ' | e=0 bytes=16 hash=130776d789eb43c5')
    lost = seq(q + ' | e=0 bytes=16 hash=88201fb960ff6465')
    noted = with_notes(seq(q + ' | e=0 bytes=16 hash=88201fb960ff6465'), [(0, 'D7')])
    check('D7: raw and native lost the texels, B kept them', classified(lost, spec, noted),
          'host-deviation:D7')
    check('D7 needs the note', classified(lost, spec, lost), 'backend')
    check('D7 needs native to agree with the raw host (its texels are the host\'s)',
          classified(lost, spec, with_notes(seq(q + ' | e=0 bytes=16 hash=1'), [(0, 'D7')])),
          'three-way')
    short = seq(q + ' | e=0 bytes=4 hash=130776d789eb43c5')
    check('D7 needs the same size', classified(lost, short, noted), 'backend')


def test_d8():
    """D8: a list that draws from a colour array and then sends colours per vertex; the rule
    fires at the list's call, in that order only."""
    body = ['NewList 3 GL_COMPILE | e=0', 'Arrays DrawArrays GL_TRIANGLES 3 VC 77 | e=0',
            'Prim GL_QUADS C4f+V3f 4 | e=0', 'EndList | e=0', 'CallList 3 | e=0']
    check('D8 fires at the CallList of such a list', dt.triggers(seq(*body)).get('D8'), 4)
    swapped = [body[0], body[2], body[1]] + body[3:]
    check('D8 needs the colour array first', dt.triggers(seq(*swapped)).get('D8'), None)
    plain = [body[0], 'Arrays DrawArrays GL_TRIANGLES 3 VN 77 | e=0'] + body[2:]
    check('D8 needs a colour array', dt.triggers(seq(*plain)).get('D8'), None)
    check('D8 needs the list called', dt.triggers(seq(*body[:4])).get('D8'), None)
    calls = body[:4] + ['CallLists GL_UNSIGNED_BYTE 2 1 3 | e=0']
    check('D8 fires at a CallLists of such a list (seed 33550)', dt.triggers(seq(*calls)).get('D8'),
          4)
    based = body[:4] + ['ListBase 1 | e=0', 'CallLists GL_UNSIGNED_BYTE 1 2 | e=0']
    check('D8 adds ListBase', dt.triggers(seq(*based)).get('D8'), 5)
    other = body[:4] + ['CallLists GL_UNSIGNED_BYTE 1 2 | e=0']
    check('D8 needs that list among those called', dt.triggers(seq(*other)).get('D8'), None)


def test_d9():
    """D9: a PopAttrib of a frame pushed with CURRENT_BIT (or every bit), executed or in a list
    called; not a frame of other bits, not a pop compiled only."""
    def at(*ops):
        return dt.triggers(seq(*ops)).get('D9')
    check('D9 fires at the pop of a CURRENT_BIT frame',
          at('PushAttrib GL_CURRENT_BIT | e=0', 'TexCoord4f 1 0 0 1 | e=0', 'PopAttrib | e=0'), 2)
    check('D9 fires for GL_ALL_ATTRIB_BITS', at('PushAttrib GL_ALL_ATTRIB_BITS | e=0',
                                                'PopAttrib | e=0'), 1)
    check('D9 needs the current bit', at('PushAttrib GL_TEXTURE_BIT | e=0', 'PopAttrib | e=0',
                                         'PushAttrib 0x42000 | e=0', 'PopAttrib | e=0'), None)
    check('D9 pops in order: the inner frame is the texture one',
          at('PushAttrib GL_CURRENT_BIT | e=0', 'PushAttrib GL_TEXTURE_BIT | e=0',
             'PopAttrib | e=0'), None)
    check('D9 ignores a pop compiled, fires where the list is called',
          at('PushAttrib GL_CURRENT_BIT | e=0', 'NewList 2 GL_COMPILE | e=0', 'PopAttrib | e=0',
             'EndList | e=0', 'CallList 2 | e=0'), 4)
    check('D9 needs a successful pop', at('PushAttrib GL_CURRENT_BIT | e=0',
                                          'PopAttrib | e=INVALID_OPERATION'), None)


def test_d10():
    """D10: glCallLists, right after an array draw, of a list whose last draw sending one of the
    array's attributes is followed by a compiled command; not glCallList, not after another
    draw, not when the list ends with that draw."""
    body = ['NewList 4 GL_COMPILE | e=0', 'Sphere 0 0 0 0.5 6 5 NT | e=0',
            'Enable GL_TEXTURE_2D | e=0', 'EndList | e=0',
            'Arrays DrawArrays GL_TRIANGLE_STRIP 6 VNT 7 | e=0', 'CallLists GL_UNSIGNED_INT 1 4 | e=0']
    check('D10 fires at the CallLists', dt.triggers(seq(*body)).get('D10'), 5)
    single = body[:5] + ['CallList 4 | e=0']
    check('D10 needs CallLists', dt.triggers(seq(*single)).get('D10'), None)
    between = body[:5] + ['Rect 0 0 1 1 | e=0', body[5]]
    check('D10 needs the array draw last', dt.triggers(seq(*between)).get('D10'), None)
    ends = [body[0], body[2], body[1]] + body[3:]
    check('D10 needs a command after the draw', dt.triggers(seq(*ends)).get('D10'), None)
    other = body[:4] + ['Arrays DrawArrays GL_TRIANGLE_STRIP 6 VC 7 | e=0', body[5]]
    check('D10 needs an attribute the list sends', dt.triggers(seq(*other)).get('D10'), None)
    based = body[:5] + ['ListBase 2 | e=0', 'CallLists GL_UNSIGNED_BYTE 1 2 | e=0']
    check('D10 adds ListBase', dt.triggers(seq(*based)).get('D10'), 6)


def test_d11():
    """D11: a current value queried in a COMPILE_AND_EXECUTE list after a draw compiled in it,
    where native agrees with the raw host (Mesa draws the list late)."""
    q = 'GetFloatv GL_CURRENT_TEXTURE_COORDS'
    draw = 'Prim GL_QUADS T3f+V3f 4 0 0 1 0 0 0 1 0 0 1 0 1 0 0 1 0 1 0 0 1 0 1 0 1 | e=0'
    def cls(mode='GL_COMPILE_AND_EXECUTE', body=(draw,), query=q):
        lines = ['NewList 1 %s | e=0' % mode] + list(body)
        raw = seq(*lines, query + ' | e=0 v=0.31,-0.47,0.83,1')
        spec = seq(*lines, query + ' | e=0 v=0,1,0,1')
        return classified(raw, spec, raw)
    check('D11: the value from before the list\'s draw', cls(), 'host-deviation:D11')
    check('D11 needs COMPILE_AND_EXECUTE', cls(mode='GL_COMPILE'), 'backend')
    check('D11 needs a draw compiled before the query', cls(body=()), 'backend')
    check('D11 is a current value only', cls(query='GetFloatv GL_MODELVIEW_MATRIX'), 'backend')


D12_DRAWS = {
    'V': 'Prim GL_TRIANGLES V3f 3 -0.9 -0.9 0 0.9 -0.9 0 0 0.9 0',
    'N': 'Prim GL_TRIANGLES N3f+V3f 3 0 0 1 -0.9 -0.9 0 0 0 1 0.9 -0.9 0 0 0 1 0 0.9 0',
    'N2': 'Prim GL_TRIANGLES N3f+V2f 3 0 0 1 -0.9 -0.9 0 0 1 0.9 -0.9 0 0 1 0 0.9',
    'T': 'Prim GL_TRIANGLES T2f+V3f 3 0 0 -0.9 -0.9 0 1 0 0.9 -0.9 0 0 1 0 0.9 0',
    'T4': 'Prim GL_TRIANGLES T4f+V3f 3 0 0 0 1 -0.9 -0.9 0 1 0 0 1 0.9 -0.9 0 0 1 0 1 0 0.9 0',
    'C': 'Prim GL_TRIANGLES C3f+V3f 3 1 0 0 -0.9 -0.9 0 0 1 0 0.9 -0.9 0 0 0 1 0 0.9 0',
    'S': 'Sphere 0.287 0.096 -0.229 0.451 6 5 NT',
    'R': 'Rect -0.3 -0.4 0.7 0.1',
    'BB': 'BadInBegin TexGeni',
    'AE': 'Arrays ArrayElement GL_TRIANGLES 3 VN 5',
    'D': 'Arrays DrawArrays GL_TRIANGLES 3 V 5',
    'DN': 'Arrays DrawArrays GL_TRIANGLES 3 VN 5',
    'DT': 'Arrays DrawArrays GL_TRIANGLES 3 VT 5',
    'DE': 'Arrays DrawElements GL_TRIANGLE_FAN 24 VNT 512466984',
    'E': 'Enable GL_TEXTURE_2D',
    'G': 'GetIntegerv GL_MODELVIEW_STACK_DEPTH',
    'CL': 'Color4f 1 0 0 1',
    # seed 58044's list, whose immediate draw after the array draw does not end the state
    'C4V2': 'Prim GL_TRIANGLES N3f+T3fv+C4f+V2f 3 0 0 1 0.1 0.2 0.9 1 0 0 1 -0.9 -0.9 0 0 1 0.2 '
            '0.1 0.9 0 1 0 1 0.9 -0.9 0 0 1 0.1 0.1 0.9 0 0 1 1 0 0.9',
    'NTCM': 'Prim GL_TRIANGLES N3f+T2f+C3f+M4f1+V3f 3 0 0 1 0 0 1 0 0 0 0 0 1 -0.9 -0.9 0 0 0 1 '
            '1 0 0 1 0 1 0 0 1 0.9 -0.9 0 0 0 1 0 1 0 0 1 0 1 0 1 0 0.9 0',
    'DES': 'Arrays DrawElements GL_TRIANGLE_STRIP 8 VNT 984904258',
    'NTC3': 'Prim GL_TRIANGLES N3f+T3fv+C3f+V3f 3 0 0 1 0.1 0.2 0.9 1 0 0 -0.9 -0.9 0 0 0 1 0.2 '
            '0.1 0.9 0 1 0 0.9 -0.9 0 0 0 1 0.1 0.1 0.9 0 0 1 0 0.9 0',
}
# list bodies (keys above) and whether calling the list leaves Mesa inside a glBegin: what was
# measured on Mesa 22.3 (llvmpipe) with the probe Judge.d12 uses, checked by test_d12_host; no
# model of the trigger is kept: the judge measures each sequence (seed 58044 broke the last one)
D12_BODIES = [
    ('N T D', True), ('N C D D', True), ('T N D', True), ('C N D', True), ('N V T D', True),
    ('T T4 D', True), ('N2 N D', True), ('T BB D', True), ('N S DE', True),
    ('DN N T D', True), ('N T D E', True), ('N T G D', True), ('N T D E V', True),
    ('V N D', False), ('N V D', False), ('N N D', False), ('T T D', False), ('N N2 D', False),
    ('N R D', False), ('N T', False), ('N T R', False), ('N DT', False), ('DN T D', False),
    ('N DN T D', False), ('N T E D', False), ('N E T D', False), ('N T CL D', False),
    ('N CL T D', False), ('N T D V', False), ('N T D AE', False), ('N T D R', False),
    ('AE C D', True), ('N T AE D', True), ('C4V2 NTCM DES NTC3', True), ('C4V2 NTCM DES', True),
    ('NTCM DES NTC3', False), ('C4V2 DES NTC3', False),
]


def d12_body(keys):
    return [D12_DRAWS[k] for k in keys.split()]


def probed(res):
    """A raw host's run of d12_probe_text: RES is (op, result) for each op, the probe's answer
    after it 'v=1' or 'v=0'; the first probe answers v=1."""
    ops = [dt.D12_PROBE + ' | e=0 v=1']
    for op, r, after in res:
        ops += [op + ' | ' + r, dt.D12_PROBE + ' | e=0 ' + after]
    return seq(*ops)


def test_d12():
    """D12: the items from a list call that leaves Mesa inside a glBegin (the probe) to the
    command that ends it, and the image; nothing else."""
    ops = [('NewList 1 GL_COMPILE', 'e=0', 'v=1'), ('PopMatrix', 'e=0', 'v=1'),
           ('EndList', 'e=0', 'v=1'), ('CallList 1', 'e=0', 'v=0'), ('Enable 0x1234', 'e=0', 'v=0'),
           (D12_DRAWS['T'], 'e=STACK_UNDERFLOW', 'v=1'), ('PopMatrix', 'e=STACK_UNDERFLOW', 'v=1')]
    st = dt.d12_stuck(probed(ops))
    check('D12 probe: stuck from the call to the command that ends it', st, {3: True, 4: True})
    for k, what in ((3, 'the call'), (4, 'a command after it'), (5, 'the glBegin/glEnd that ends it')):
        check('D12 covers %s' % what, dt.d12(st, k), True)
    check('D12 ends after the command that ends it', dt.d12(st, 6), False)
    check('D12 does not reach before the call', dt.d12(st, 2), False)
    check('D12 covers the image', dt.d12(st, 'image'), True)
    check('D12 needs the probe to say so', dt.d12(dt.d12_stuck(probed(
        [(o, r, 'v=1') for o, r, _ in ops])), 'image'), False)
    other = ops[:3] + [('Enable GL_LIGHTING', 'e=0', 'v=0')] + ops[4:]
    check('D12 needs a list call to begin the state', dt.d12_stuck(probed(other)), {})
    broken = probed(ops)
    broken.complete = False
    check('D12 needs the probe run complete', dt.d12_stuck(broken), None)


def test_d12_host(runner):
    """D12 on the raw host: the probe, after every op as Judge.d12 places it, sees Mesa inside
    a glBegin after the call exactly for the list bodies measured so (glIsEnabled answers
    GL_FALSE there), and sees it end at the program's next glBegin/glEnd but not at a glRect."""
    def run(texts):
        return [runner.replay('raw', [t], ['--no-image'])[0].get(0) for t in texts]
    bodies = ['NewList 1 GL_COMPILE\n%s\nEndList\nCallList 1\n%s\nRect -0.3 -0.4 0.7 0.1\n'
              'PopMatrix' % ('\n'.join(d12_body(keys)), D12_DRAWS['T']) for keys, _ in D12_BODIES]
    plain = run(bodies)
    probes = run([dt.d12_probe_text(p) for p in plain])
    for (keys, want), pl, pr in zip(D12_BODIES, plain, probes):
        st = dt.d12_stuck(pr) if pr is not None else None
        n = len(keys.split())
        check('D12 probe on the host: list %s' % keys, None if st is None else st.get(n + 2, False),
              want)
        if want and st is not None:
            check('D12 on the host: list %s ends at the program\'s glBegin/glEnd' % keys,
                  (st.get(n + 3, False), st.get(n + 4, False)), (False, False))
    after = 'NewList 1 GL_COMPILE\n%s\nEndList\nCallList 1\nRect -0.3 -0.4 0.7 0.1\nPopMatrix\n%s' % (
        '\n'.join(d12_body('N T D')), D12_DRAWS['T'])
    st = dt.d12_stuck(run([dt.d12_probe_text(run([after])[0])])[0])
    check('D12 on the host: a glRect does not end it', st, {5: True, 6: True, 7: True})


def test_d7_notes(runner):
    """dt_judge.c: where the program notes D7 (a level-0 image that does not fit the object's
    images of levels >= 1), run on the raw host."""
    nx1 = 'TexImage2D GL_TEXTURE_CUBE_MAP_NEGATIVE_X 1 GL_ALPHA 2 2 0 GL_RGBA GL_UNSIGNED_BYTE 834'
    nz0 = 'TexImage2D GL_TEXTURE_CUBE_MAP_NEGATIVE_Z 0 GL_RGBA 4 4 0 GL_RGBA GL_UNSIGNED_BYTE 490'
    get = 'GetTexImage GL_TEXTURE_CUBE_MAP_NEGATIVE_X 1 GL_RGBA GL_UNSIGNED_BYTE'
    cases = [
        ('D7 note: another format at level 0', [nx1, nz0, get], [(2, 'D7')]),
        ('D7 note: none before the level-0 image', [nx1, get, nz0], []),
        ('D7 note: none when level 0 fits', [nx1, nz0.replace('GL_RGBA 4', 'GL_ALPHA 4'), get], []),
        ('D7 note: another size at level 0', [nx1, nz0.replace('GL_RGBA 4 4', 'GL_ALPHA 8 8'),
                                              get], [(2, 'D7')]),
        ('D7 note: none after the image is specified again', [nx1, nz0, nx1, get], []),
        ('D7 note: none for another object', [nx1, nz0, 'BindTexture GL_TEXTURE_CUBE_MAP 4', get],
         []),
        ('D7 note: none after the object is deleted',
         ['BindTexture GL_TEXTURE_CUBE_MAP 3', nx1, nz0, 'DeleteTextures 3',
          'BindTexture GL_TEXTURE_CUBE_MAP 3', get], []),
        ('D7 note: a level-0 image compiled, not executed', [nx1, 'NewList 1 GL_COMPILE', nz0,
                                                            'EndList', get], []),
        ('D7 note: the query inside a GL_COMPILE list', [nx1, nz0, 'NewList 1 GL_COMPILE', get],
         [(3, 'D7')]),
        ('D7 note: a level-0 image executed in a COMPILE_AND_EXECUTE list',
         [nx1, 'NewList 1 GL_COMPILE_AND_EXECUTE', nz0, get], [(3, 'D7')]),
    ]
    texts = ['# seed: %d\n%s' % (i, '\n'.join(c[1])) for i, c in enumerate(cases)]
    got = runner.replay('raw', texts, ['--notes', '--no-image'])[0]
    for i, (name, _, want) in enumerate(cases):
        s = got.get(i)
        check(name, None if s is None else [n for n in s.notes if n[1] == 'D7'], want)


CUBE = ['BindTexture GL_TEXTURE_CUBE_MAP 1'] + [
    'TexImage2D GL_TEXTURE_CUBE_MAP_%s 0 GL_RGBA 8 8 0 GL_RGBA GL_UNSIGNED_BYTE %d' % (f, 11 * k)
    for k, f in enumerate(('POSITIVE_X', 'NEGATIVE_X', 'POSITIVE_Y', 'NEGATIVE_Y', 'POSITIVE_Z',
                           'NEGATIVE_Z'))]
EXACT = ['TexParameteri GL_TEXTURE_CUBE_MAP GL_TEXTURE_MIN_FILTER GL_LINEAR',
         'TexParameteri GL_TEXTURE_CUBE_MAP GL_TEXTURE_MAG_FILTER GL_LINEAR',
         'TexParameteri GL_TEXTURE_CUBE_MAP GL_TEXTURE_WRAP_S GL_CLAMP_TO_EDGE',
         'TexParameteri GL_TEXTURE_CUBE_MAP GL_TEXTURE_WRAP_T GL_CLAMP_TO_EDGE']
ENABLE = ['Enable GL_TEXTURE_CUBE_MAP']
DRAW = ['Sphere 0.0 0.0 -0.2 0.6 8 4 N']


def test_d13_trigger():
    """D13's trigger: a cube face's TexImage2D from GL_BGRA data that succeeded."""
    ti = 'TexImage2D %s 0 GL_RGBA 1 1 0 %s GL_UNSIGNED_BYTE 335 | %s'
    def trig(target='GL_TEXTURE_CUBE_MAP_POSITIVE_Z', fmt='GL_BGRA', res='e=0'):
        return dt.bgra_faces(seq(ti % (target, fmt, res)))
    check('D13 trigger: a BGRA face', trig(), True)
    check('D13 trigger: not an RGBA face', trig(fmt='GL_RGBA'), False)
    check('D13 trigger: not a failed upload', trig(res='e=INVALID_VALUE'), False)
    check('D13 trigger: not a 2D texture', trig(target='GL_TEXTURE_2D'), False)
    check('D13 trigger: not the proxy', trig(target='GL_PROXY_TEXTURE_CUBE_MAP'), False)
    img = (1, 'image', '')
    check('D13 is tried for a backend image divergence', dt.d13_candidate(
        ('backend',) + img[1:], seq(ti % ('GL_TEXTURE_CUBE_MAP_POSITIVE_Z', 'GL_BGRA', 'e=0'))), True)
    check('D13 is not tried where native agrees with the backend', dt.d13_candidate(
        ('layer',) + img[1:], seq(ti % ('GL_TEXTURE_CUBE_MAP_POSITIVE_Z', 'GL_BGRA', 'e=0'))), False)


def test_d13(runner):
    """D13: the raw host run again with the BGRA faces given in RGBA order must draw what the
    backend drew; then the divergence is Mesa's, otherwise it stays the backend's."""
    faces = ['TexImage2D GL_TEXTURE_CUBE_MAP_%s 0 GL_RGBA 1 1 0 GL_RGBA GL_UNSIGNED_BYTE %d' %
             (f, 100 + 37 * k) for k, f in enumerate(('POSITIVE_X', 'NEGATIVE_X', 'POSITIVE_Y',
                                                     'NEGATIVE_Y', 'NEGATIVE_Z'))]
    bgra = 'TexImage2D GL_TEXTURE_CUBE_MAP_POSITIVE_Z 0 GL_RGBA 1 1 0 GL_BGRA GL_UNSIGNED_BYTE 335'
    rect = 'Rect -0.199 -0.699 0.679 0.121'
    text = '\n'.join(faces + ['Enable GL_TEXTURE_CUBE_MAP', bgra, rect])
    moved = text.replace(rect, 'Rect -0.299 -0.699 0.679 0.121')
    raw, rgba, rgba_moved = [runner.replay('raw', [t], x)[0].get(0) for t, x in (
        (text, []), (text, ['--bgra-as-rgba']), (moved, ['--bgra-as-rgba']))]
    check('D13 control: Mesa swaps the BGRA face (raw differs from the same texels in RGBA)',
          raw.image != rgba.image, True)
    judge = dt.Judge(runner, 'clip')
    def cls(other):
        masks = judge.aux('raw', [('text', text)], ['--mask'])[0].image
        out = [('backend', 'image', '')]
        judge.d13(out, [raw], [other], {0: (masks, masks)}, [('text', text)])
        return out[0][0]
    check('D13: the backend draws the face as given', cls(rgba), 'host-deviation:D13')
    check('D13 excuses no backend that draws Mesa\'s swapped face', cls(raw), 'backend')
    check('D13 excuses no other difference', cls(rgba_moved), 'backend')


def test_d14_refused():
    """D14's re-run text: the single commands the host refused go, nothing else."""
    s = seq('TexImage2D GL_TEXTURE_CUBE_MAP_POSITIVE_X -1 GL_RGBA 1 1 0 GL_RGBA GL_UNSIGNED_BYTE 5'
            ' | e=INVALID_VALUE', 'Enable GL_LIGHTING | e=0', 'PopMatrix | e=STACK_UNDERFLOW',
            'NewList 1 GL_COMPILE | e=0', 'PopMatrix | e=0', 'Enable 0x1234 | e=INVALID_ENUM',
            'EndList | e=0', 'Prim 0x1234 V3f 1 0 0 0 | e=INVALID_ENUM,INVALID_OPERATION',
            'CallList 1 | e=STACK_UNDERFLOW')
    check('D14 drops refused single commands outside lists only', dt.without_refused(s),
          'Enable GL_LIGHTING\nNewList 1 GL_COMPILE\nPopMatrix\nEnable 0x1234\nEndList\n'
          'Prim 0x1234 V3f 1 0 0 0\nCallList 1\n')
    check('D14 needs a refused command', dt.without_refused(seq('Enable GL_LIGHTING | e=0')), None)


def test_copied():
    """A GetTexImage of a face copied from the framebuffer: which copy wrote it, and whether the
    frames differ where it read."""
    copy = 'CopyTexImage2D GL_TEXTURE_CUBE_MAP_NEGATIVE_Y 0 GL_RGBA 9 3 4 4 0'
    get = 'GetTexImage GL_TEXTURE_CUBE_MAP_NEGATIVE_Y 0 GL_RGBA GL_UNSIGNED_BYTE | e=0 bytes=64'
    def at(*between):
        ops = ['Prim GL_TRIANGLES V3f 3 0 0 0 1 0 0 0 1 0 | e=0', copy + ' | e=0'] + \
            [b + ' | e=0' if '|' not in b else b for b in between] + [get]
        return dt.copy_before(seq(*ops), len(ops) - 1)
    check('copy: the copy wrote the face', at(), 1)
    check('copy: another face or target does not matter', at(
        'TexImage2D GL_TEXTURE_CUBE_MAP_POSITIVE_X 0 GL_RGBA 4 4 0 GL_RGBA GL_UNSIGNED_BYTE 5',
        'BindTexture GL_TEXTURE_2D 3'), 1)
    check('copy: a later TexSubImage2D of the face', at(
        'TexSubImage2D GL_TEXTURE_CUBE_MAP_NEGATIVE_Y 0 0 0 1 1 GL_RGBA GL_UNSIGNED_BYTE 5'), None)
    check('copy: a refused TexSubImage2D of the face does not', at(
        'TexSubImage2D GL_TEXTURE_CUBE_MAP_NEGATIVE_Y 0 9 9 1 1 GL_RGBA GL_UNSIGNED_BYTE 5'
        ' | e=INVALID_VALUE'), 1)
    check('copy: a rebinding', at('BindTexture GL_TEXTURE_CUBE_MAP 2'), None)
    def bound(*between):
        ops = ['BindTexture GL_TEXTURE_CUBE_MAP 3 | e=0', copy + ' | e=0'] + \
            [b + ' | e=0' for b in between] + [get]
        return dt.copy_before(seq(*ops), len(ops) - 1)
    check('copy: the same cube bound again', bound('BindTexture GL_TEXTURE_CUBE_MAP 3'), 1)
    check('copy: another cube and back', bound('BindTexture GL_TEXTURE_CUBE_MAP 2',
                                               'BindTexture GL_TEXTURE_CUBE_MAP 3'), None)
    check('copy: compiled is not executed', at('NewList 1 GL_COMPILE', copy, 'EndList'), 1)
    # GL 1.3 5.4: a call executes the commands of the lists it calls (seed 58595)
    check('copy: a call of a list that draws', at('NewList 1 GL_COMPILE', 'Rect 0 0 1 1',
                                                  'EndList', 'CallList 1'), 1)
    check('copy: a call of no list', at('CallLists GL_UNSIGNED_BYTE 2 4 5'), 1)
    check('copy: a called list rebinds', at('NewList 1 GL_COMPILE', 'BindTexture GL_TEXTURE_CUBE_MAP 2',
                                            'EndList', 'CallList 1'), None)
    check('copy: a nested call writes the face', at(
        'NewList 2 GL_COMPILE', copy, 'EndList', 'NewList 1 GL_COMPILE', 'CallList 2', 'EndList',
        'CallList 1'), None)
    check('copy: a deleted list is no call', at('NewList 1 GL_COMPILE', 'PopAttrib', 'EndList',
                                                'DeleteLists 1 1', 'CallList 1'), 1)
    check('copy: a COMPILE_AND_EXECUTE list executes its copy', at(
        'NewList 1 GL_COMPILE_AND_EXECUTE', copy, 'EndList'), 3)
    check('copy: a COMPILE_AND_EXECUTE list rebinds', at(
        'NewList 1 GL_COMPILE_AND_EXECUTE', 'ActiveTexture 1', 'EndList'), None)
    check('copy: Mesa\'s INVALID_OPERATION in a COMPILE_AND_EXECUTE list (D5): unknown', at(
        'NewList 1 GL_COMPILE_AND_EXECUTE', 'PopAttrib | e=INVALID_OPERATION', 'EndList'), None)
    check('copy: a refused PopAttrib in a COMPILE_AND_EXECUTE list', at(
        'NewList 1 GL_COMPILE_AND_EXECUTE', 'PopAttrib | e=STACK_UNDERFLOW', 'EndList'), 1)
    a = bytes(4 * 32 * 32)
    b = bytearray(a)
    b[4 * (4 * 32 + 10)] = 1                  # pixel (10, 4): inside the copy's 9..12 x 3..6
    check('copy: frames that differ inside the region', dt.region_differs(a, bytes(b), copy), True)
    c = bytearray(a)
    c[4 * (20 * 32 + 20)] = 1
    check('copy: frames that differ outside it only', dt.region_differs(a, bytes(c), copy), False)


# seed 13061, shrunk: Mesa's glColor3f in the last sphere keeps the alpha of the glColor4ub before
# it, unless the refused cube-map TexImage2D comes between the draws before
D14_SEQ = [
    'Arrays ArrayElement GL_TRIANGLE_FAN 13 VNC 413482836',
    'TexImage2D GL_TEXTURE_CUBE_MAP_POSITIVE_X -1 GL_RGB5 1 1 0 GL_RGBA GL_UNSIGNED_BYTE 641',
    'Sphere -0.250 0.107 -0.192 0.706 7 6 NC',
    'Prim GL_TRIANGLES N3f+T3fv+V3f 3 0.038 -0.545 -0.522 0.528 -0.245 -0.318 0.602 0.849 -0.861'
    ' -0.732 0.223 0.713 -0.474 -0.305 -0.722 0.344 0.536 -0.960 -0.153 -0.026 -0.972 0.789'
    ' 0.226 -0.799 -0.439 -0.517 -0.713',
    'Color4f 0.1 0.2 0.3 0.08',
    'Sphere 0.353 -0.394 -0.098 0.842 11 5 NC',
]


def test_d14(runner):
    """D14: where the raw host without the commands it refused draws what the backend drew, and
    not what it drew with them, the difference is the refused commands' effect on the host."""
    text = '\n'.join(D14_SEQ)
    gone = '\n'.join(l for l in D14_SEQ if not l.startswith('TexImage2D'))
    moved = gone.replace('Sphere 0.353', 'Sphere 0.303')
    raw, without, without_moved = [runner.replay('raw', [t])[0].get(0) for t in (text, gone, moved)]
    check('D14 control: on Mesa the refused TexImage2D changes the picture (GL 1.3 2.5: it may not)',
          raw.image != without.image, True)
    check('D14 control: the refused command is the only one', dt.without_refused(raw), gone + '\n')
    check_rule(runner, 'd14', raw, text, 'backend', without,
               'what the host draws without the refused command', without_moved)


def test_d15_inline():
    """D15's re-run text: each list call outside compilation becomes the list's compiled
    commands; queries and other commands not compiled stay where they ran."""
    s = seq('NewList 1 GL_COMPILE | e=0', 'Color4f 1 0 0 1 | e=0', 'GetFloatv GL_CURRENT_COLOR | e=0 v=1',
            'EndList | e=0', 'NewList 2 GL_COMPILE | e=0', 'CallList 1 | e=0', 'Rect 0 0 1 1 | e=0',
            'EndList | e=0', 'ListBase 1 | e=0', 'CallLists GL_UNSIGNED_BYTE 2 1 0 | e=0',
            'CallList 9 | e=0')
    check('D15 inlines nested calls and ListBase', dt.inline_lists(s).splitlines()[8:],
          ['ListBase 1', 'Color4f 1 0 0 1', 'Rect 0 0 1 1', 'Color4f 1 0 0 1'])
    check('D15 keeps the definitions and the query where it ran',
          dt.inline_lists(s).splitlines()[:3], ['NewList 1 GL_COMPILE', 'Color4f 1 0 0 1',
                                                'GetFloatv GL_CURRENT_COLOR'])
    check('D15 needs a call', dt.inline_lists(seq('Rect 0 0 1 1 | e=0')), None)
    selfcall = seq('NewList 1 GL_COMPILE | e=0', 'Rect 0 0 1 1 | e=0', 'CallList 1 | e=0',
                   'EndList | e=0', 'CallList 1 | e=0')
    check('D15 runs a list that calls itself to the nesting limit (GL 1.3 5.4)',
          dt.inline_lists(selfcall).splitlines()[4:], ['Rect 0 0 1 1'] * dt.MAX_LIST_NESTING)
    twice = seq('NewList 1 GL_COMPILE | e=0', 'CallList 1 | e=0', 'CallList 1 | e=0',
                'EndList | e=0', 'CallList 1 | e=0')
    check('D15 leaves a list whose calls double per level', dt.inline_lists(twice), None)


# seed 93364, shrunk (keeping the D15 re-run's verdict): Mesa draws the sphere of a called list
# (after a glActiveTexture compiled into it) with the colour array's colour, not the last glColor3f
# of the immediate draw before it; given directly, it draws it right
D15_SEQ = ['NewList 3 GL_COMPILE', 'Arrays DrawRangeElements GL_TRIANGLE_FAN 10 VNTC1 167706790', 'Prim GL_TRIANGLES N3f+T2f+C3f+V3f 6 -0.776 0.374 0.294 0.057 0.465 0.837 0.852 0.778 -0.421 -0.607 0.929 0.834 -0.179 -0.856 -0.259 0.527 0.500 0.620 0.873 0.446 -0.915 -0.667 -0.910 -0.158 0.482 0.178 0.071 0.525 0.066 0.737 -0.245 -0.502 -0.263 0.237 -0.620 0.778 0.509 -0.374 0.031 0.479 0.761 0.163 -0.918 -0.227 0.094 0.334 -0.085 -0.916 -0.615 0.629 0.787 0.653 -0.575 -0.832 -0.281 0.580 -0.829 0.859 -0.740 -0.790 0.642 0.499 0.563 -0.834 -0.155 0.727', 'ActiveTexture 1', 'Sphere 0.044 0.140 -0.157 0.873 11 5 N', 'EndList', 'CallLists GL_UNSIGNED_BYTE 2 2 3']


def test_d15(runner):
    """D15: where the raw host given the lists' commands directly draws what the backend drew,
    and not what it drew through the lists, the difference is Mesa's list execution."""
    text = '\n'.join(D15_SEQ)
    raw = runner.replay('raw', [text])[0].get(0)
    inlined = dt.inline_lists(raw)
    direct = runner.replay('raw', [inlined])[0].get(0)
    moved = runner.replay('raw', [inlined.replace('Sphere 0.044', 'Sphere 0.094')])[0].get(0)
    check('D15 control: on Mesa the list draws another picture than its commands given directly',
          raw.image != direct.image, True)
    check_rule(runner, 'd15', raw, text, 'backend', direct,
               'what the commands given directly draw', moved, drew='the lists drew',
               also=('layer',))


def test_d17_flushes():
    """D17's re-run text: the sequence itself (run with --flush-ends), when it has two blocks."""
    quad = 'Prim GL_QUADS V3f 4 ' + ' '.join(['0.1'] * 12) + ' | e=0'
    two = seq(quad, 'Color4f 1 0 0 1 | e=0', 'Rect 0 0 1 1 | e=0')
    check('D17 re-runs the same op lines', dt.with_flushes(two),
          'Prim GL_QUADS V3f 4 ' + ' '.join(['0.1'] * 12) + '\nColor4f 1 0 0 1\nRect 0 0 1 1\n')
    check('D17 counts ArrayElement blocks',
          dt.with_flushes(seq(quad, 'Arrays ArrayElement GL_QUADS 4 V 1 | e=0')) is not None, True)
    check('D17 needs two blocks', dt.with_flushes(seq(quad, 'Arrays DrawArrays GL_QUADS 4 V 1 | e=0')),
          None)


# seed 10573 shrunk: a GL_QUADS block with a vertex above y = w, then a glRect inside the view
# volume; llvmpipe merges the two into one draw and splits the rectangle along 1-3 as it splits
# the clipped quad, flushed between them it splits the rectangle along 0-2 (clip's choice)
D17_SEQ = [
    'TexImage2D GL_TEXTURE_CUBE_MAP_POSITIVE_X 0 GL_RGBA 16 16 0 GL_RGBA GL_UNSIGNED_BYTE 632',
    'TexImage2D GL_TEXTURE_CUBE_MAP_NEGATIVE_X 0 GL_RGBA 16 16 0 GL_RGBA GL_UNSIGNED_BYTE 687',
    'TexImage2D GL_TEXTURE_CUBE_MAP_POSITIVE_Y 0 GL_RGBA 16 16 0 GL_RGBA GL_UNSIGNED_BYTE 781',
    'TexImage2D GL_TEXTURE_CUBE_MAP_NEGATIVE_Y 0 GL_RGBA 16 16 0 GL_RGBA GL_UNSIGNED_BYTE 258',
    'TexImage2D GL_TEXTURE_CUBE_MAP_POSITIVE_Z 0 GL_RGBA 16 16 0 GL_RGBA GL_UNSIGNED_BYTE 473',
    'TexImage2D GL_TEXTURE_CUBE_MAP_NEGATIVE_Z 0 GL_RGBA 16 16 0 GL_RGBA GL_UNSIGNED_BYTE 893',
    'TexParameteri GL_TEXTURE_CUBE_MAP GL_TEXTURE_MIN_FILTER GL_NEAREST',
    'TexParameteri GL_TEXTURE_CUBE_MAP GL_TEXTURE_MAG_FILTER GL_NEAREST',
    'TexParameteri GL_TEXTURE_CUBE_MAP GL_TEXTURE_WRAP_S GL_CLAMP_TO_EDGE',
    'TexParameteri GL_TEXTURE_CUBE_MAP GL_TEXTURE_WRAP_T GL_CLAMP_TO_EDGE',
    'Enable GL_TEXTURE_CUBE_MAP',
    'TexGeni GL_T GL_TEXTURE_GEN_MODE GL_REFLECTION_MAP',
    'Enable GL_TEXTURE_GEN_T',
    'Translatef 0.065 0.142 0.158',
    'Prim GL_QUADS N3fv+T3f+V3fv 4 0.161 0.769 -0.830 0.828 -0.236 -0.515 -0.456 0.481 -0.229 0.058 -0.650 0.270 -0.259 -0.166 0.412 -0.937 0.750 0.891 -0.940 -0.878 0.617 -0.780 0.898 0.537 0.021 -0.928 0.303 0.968 0.815 0.245 -0.979 -0.609 0.187 -0.307 0.238 -0.393',
    'Rect -0.901 -0.035 0.006 0.060',
]


def test_d17(runner):
    """D17: where the raw host with a glFlush after every glEnd and glRect draws what the backend
    drew, and not what it drew without them, the difference is llvmpipe's merge of the blocks."""
    text = '\n'.join(D17_SEQ)
    moved = text.replace('Rect -0.901', 'Rect -0.851')
    raw = runner.replay('raw', [text])[0].get(0)
    flushed = runner.replay('raw', [text], ['--flush-ends'])[0].get(0)
    flush_op = runner.replay('raw', [text.replace('\nRect', '\nFlush\nRect')])[0].get(0)
    moved_flushed = runner.replay('raw', [moved], ['--flush-ends'])[0].get(0)
    check('D17 control: on Mesa a glFlush between the blocks changes the picture (GL 1.3 5.5: it '
          'may not)', raw.image != flushed.image, True)
    check('D17 control: --flush-ends draws what a Flush op between the blocks draws',
          flushed.image == flush_op.image, True)
    check_rule(runner, 'd17', raw, text, 'backend', flushed,
               'what the flushed host draws', moved_flushed, drew='the merged blocks drew',
               also=('layer',))


def test_lists_direct():
    """native_direct's re-run text: a COMPILE_AND_EXECUTE list's commands given directly, then
    compiled; list calls inlined; the commands not compiled only once."""
    s = seq('NewList 1 GL_COMPILE_AND_EXECUTE | e=0', 'Rect 0 0 1 1 | e=0',
            'GetFloatv GL_CURRENT_COLOR | e=0 v=1', 'EndList | e=0', 'CallList 1 | e=0',
            'NewList 2 GL_COMPILE_AND_EXECUTE | e=0', 'Color4f 1 0 0 1 | e=0')
    check('lists_direct gives the commands, then the definition', dt.lists_direct(s).splitlines(),
          ['Rect 0 0 1 1', 'GetFloatv GL_CURRENT_COLOR', 'NewList 1 GL_COMPILE', 'Rect 0 0 1 1',
           'EndList', 'Rect 0 0 1 1', 'Color4f 1 0 0 1', 'NewList 2 GL_COMPILE', 'Color4f 1 0 0 1'])
    check('lists_direct: D15 alone keeps COMPILE_AND_EXECUTE lists', dt.inline_lists(s).splitlines()[:2],
          ['NewList 1 GL_COMPILE_AND_EXECUTE', 'Rect 0 0 1 1'])
    check('lists_direct needs a list', dt.lists_direct(seq('Rect 0 0 1 1 | e=0')), None)
    nested = seq('NewList 1 GL_COMPILE_AND_EXECUTE | e=0', 'NewList 2 GL_COMPILE | e=INVALID_OPERATION',
                 'Rect 0 0 1 1 | e=0', 'EndList | e=0', 'CallList 1 | e=0')
    check('lists_direct: a NewList inside a list is no command of it', dt.lists_direct(nested).splitlines(),
          ['Rect 0 0 1 1', 'NewList 1 GL_COMPILE', 'Rect 0 0 1 1', 'EndList', 'Rect 0 0 1 1'])
    check('D15: a NewList inside a list is not called', dt.inline_lists(nested).splitlines()[-1:],
          ['Rect 0 0 1 1'])


def test_d25_unused_cube_modes():
    """D25's re-run text: the cube-map texgen modes of coordinates whose generation is never
    enabled left out, every other op as it was; nothing when a coordinate's generation is
    enabled anywhere (a list included) or when there is no such mode."""
    s = seq('TexGenf GL_R GL_TEXTURE_GEN_MODE GL_REFLECTION_MAP | e=0',
            'TexGeni GL_S GL_TEXTURE_GEN_MODE GL_NORMAL_MAP | e=0',
            'TexGeni GL_T GL_TEXTURE_GEN_MODE GL_OBJECT_LINEAR | e=0',
            'TexGeniv GL_Q GL_TEXTURE_GEN_MODE GL_NORMAL_MAP | e=0',
            'NewList 1 GL_COMPILE | e=0', 'Enable GL_TEXTURE_GEN_S | e=0', 'EndList | e=0',
            'EnableGenQ 0 0 1 1 | e=0', 'Rect 0 0 1 1 | e=0')
    check('D25 leaves out only the never-enabled coordinate\'s cube mode (r), not s (enabled in a '
          'list), t (not a cube mode) nor q (EnableGenQ)', dt.without_unused_cube_texgen_modes(s).splitlines(),
          ['TexGeni GL_S GL_TEXTURE_GEN_MODE GL_NORMAL_MAP', 'TexGeni GL_T GL_TEXTURE_GEN_MODE GL_OBJECT_LINEAR',
           'TexGeniv GL_Q GL_TEXTURE_GEN_MODE GL_NORMAL_MAP', 'NewList 1 GL_COMPILE',
           'Enable GL_TEXTURE_GEN_S', 'EndList', 'EnableGenQ 0 0 1 1', 'Rect 0 0 1 1'])
    check('D25 keeps a cube mode whose generation is enabled',
          dt.without_unused_cube_texgen_modes(seq('TexGeni GL_R GL_TEXTURE_GEN_MODE GL_REFLECTION_MAP | e=0',
                                                  'Enable GL_TEXTURE_GEN_R | e=0', 'Rect 0 0 1 1 | e=0')), None)
    check('D25 needs a cube mode', dt.without_unused_cube_texgen_modes(
        seq('TexGeni GL_R GL_TEXTURE_GEN_MODE GL_EYE_LINEAR | e=0', 'Rect 0 0 1 1 | e=0')), None)


def test_d24_wrapped():
    """D24's re-run text: lists_direct with each draw a called list runs compiled alone into a
    list of its own and called at once; draws outside lists and other commands as they were."""
    s = seq('NewList 1 GL_COMPILE | e=0', 'Color4f 1 0 0 1 | e=0', 'Rect 0 0 1 1 | e=0',
            'Arrays DrawArrays GL_QUADS 6 VC 7 | e=0', 'EndList | e=0', 'Rect 0 0 -1 -1 | e=0',
            'CallList 1 | e=0')
    w = dt.WRAP_BASE
    check('D24 wraps each called draw, not the other commands nor a draw given directly',
          dt.lists_wrapped(s).splitlines()[5:],
          ['Rect 0 0 -1 -1', 'Color4f 1 0 0 1', 'NewList %d GL_COMPILE' % (w + 1), 'Rect 0 0 1 1',
           'EndList', 'CallList %d' % (w + 1), 'NewList %d GL_COMPILE' % (w + 2),
           'Arrays DrawArrays GL_QUADS 6 VC 7', 'EndList', 'CallList %d' % (w + 2)])
    check('D24 needs a list call', dt.lists_wrapped(seq('Rect 0 0 1 1 | e=0')), None)


def test_d24_pinned():
    """D24 pins what an Arrays op compiled into a list sets back after its draw (dt_draw.c
    restore_current reads it while the list is compiled): the queries of the probe run go before
    each such op, and its values follow the op in the list."""
    s = seq('Arrays DrawArrays GL_QUADS 4 VC 1 | e=0', 'NewList 1 GL_COMPILE | e=0',
            'Arrays DrawArrays GL_QUADS 4 VNT1 2 | e=0', 'Arrays ArrayElement GL_QUADS 4 VC 3 | e=0',
            'Arrays DrawArrays GL_QUADS 4 V 4 | e=0', 'EndList | e=0', 'CallList 1 | e=0')
    at = dt.compiled_arrays(s)
    check('D24 pins the Arrays ops compiled into a list that set a value back', at, [2])
    probe_text = dt.pin_probe_text(s, at)
    check('D24 probe: the queries before the op', probe_text.splitlines()[2:7],
          list(dt.PIN_QUERIES) + ['Arrays DrawArrays GL_QUADS 4 VNT1 2'])
    res = ['e=0'] * 2 + ['e=0 v=1,0,0,1', 'e=0 v=0,0,1', 'e=0 v=33984', 'e=0 v=0.5,0.25,0,1'] + \
        ['e=0'] * 5
    probe = seq(*['%s | %s' % (o, r) for o, r in zip(probe_text.splitlines(), res)])
    pinned = dt.pinned_seq(s, at, probe)
    check('D24: the op followed by the values it compiled (unit 1 not active: the start direction)',
          [op for _, op, _ in pinned.ops][2:6],
          ['Arrays DrawArrays GL_QUADS 4 VNT1 2', 'Normal3f 0 0 1', 'TexCoord4f 0.5 0.25 0 1',
           'MultiTexCoord4f1 ' + ' '.join(dt.PIN_START_DIR)])
    failed = seq(*['%s | %s' % (o, 'e=0x502' if 'NORMAL' in o else r)
                   for o, r in zip(probe_text.splitlines(), res)])
    check('D24 pins nothing from a failed query', dt.pinned_seq(s, at, failed), None)


# seed 19266 shrunk: an incomplete cube map enabled beside a 2D texture (D1); a sphere in a
# COMPILE_AND_EXECUTE list, then an interleaved-array draw.  Native corrects the array draw and
# passes the list's sphere through (three-way); given the list's commands directly it corrects both
NATIVE_DIRECT_SEQ = [
    'Enable GL_TEXTURE_CUBE_MAP',
    'TexImage2D GL_TEXTURE_2D 0 GL_RGBA8 1 1 0 GL_RGBA GL_UNSIGNED_BYTE 196',
    'Enable GL_TEXTURE_2D',
    'NewList 1 GL_COMPILE_AND_EXECUTE',
    'Sphere -0.072 0.120 -0.295 0.667 8 6 NT',
    'EndList',
    'Arrays Interleaved GL_QUADS 10 VN 622441248',
]


def test_native_direct(runner):
    """native_direct: a three-way image divergence is a host deviation when native, given the
    lists' commands directly, agrees with the backend (and a documented trigger is there)."""
    text = '\n'.join(NATIVE_DIRECT_SEQ)
    moved = text.replace('Sphere -0.072', 'Sphere -0.022')
    raw, clip = runner.replay('raw', [text])[0].get(0), runner.replay('clip', [text])[0].get(0)
    clip_moved = runner.replay('clip', [moved])[0].get(0)
    judge = dt.Judge(runner, 'clip')
    def cls(other):
        return judge.judge(raw, other, ('text', text))[0]
    check('native_direct: D1 with the sphere in a COMPILE_AND_EXECUTE list', cls(clip),
          'host-deviation:D1')
    check('native_direct excuses no other picture', cls(clip_moved), 'three-way')


# seed 52257 shrunk: unit 0 samples the cube through a rotated texture matrix; after
# glActiveTexture(1) and a draw, a glRotatef of unit 1's texture matrix makes llvmpipe's next draw
# sample unit 0 otherwise; with unit 0 selected and unit 1 again before it, as without the glRotatef
D18_SEQ = [
    'TexImage2D GL_TEXTURE_CUBE_MAP_POSITIVE_X 0 GL_RGBA 8 8 0 GL_RGBA GL_UNSIGNED_BYTE 936',
    'TexImage2D GL_TEXTURE_CUBE_MAP_NEGATIVE_X 0 GL_RGBA 8 8 0 GL_RGBA GL_UNSIGNED_BYTE 795',
    'TexImage2D GL_TEXTURE_CUBE_MAP_POSITIVE_Y 0 GL_RGBA 8 8 0 GL_RGBA GL_UNSIGNED_BYTE 680',
    'TexImage2D GL_TEXTURE_CUBE_MAP_NEGATIVE_Y 0 GL_RGBA 8 8 0 GL_RGBA GL_UNSIGNED_BYTE 908',
    'TexImage2D GL_TEXTURE_CUBE_MAP_POSITIVE_Z 0 GL_RGBA 8 8 0 GL_RGBA GL_UNSIGNED_BYTE 335',
    'TexImage2D GL_TEXTURE_CUBE_MAP_NEGATIVE_Z 0 GL_RGBA 8 8 0 GL_RGBA GL_UNSIGNED_BYTE 459',
    'TexParameteri GL_TEXTURE_CUBE_MAP GL_TEXTURE_MIN_FILTER GL_NEAREST',
    'TexParameteri GL_TEXTURE_CUBE_MAP GL_TEXTURE_MAG_FILTER GL_NEAREST',
    'TexParameteri GL_TEXTURE_CUBE_MAP GL_TEXTURE_WRAP_S GL_CLAMP_TO_EDGE',
    'TexParameteri GL_TEXTURE_CUBE_MAP GL_TEXTURE_WRAP_T GL_CLAMP_TO_EDGE',
    'Enable GL_TEXTURE_CUBE_MAP',
    'MatrixMode GL_TEXTURE',
    'Rotatef 39.90 0.783 -0.875 -0.179',
    'ActiveTexture 1',
    'Prim GL_LINE_LOOP N3f+V3f 3 -0.107 -0.049 0.362 -0.244 0.109 0.574 0.234 0.425 0.896 0.529 0.873 -0.240 -0.877 -0.304 0.269 0.226 -0.922 -0.938',
    'Rotatef -23.97 -0.854 0.570 -0.738',
    'Sphere 0.033 -0.184 -0.301 0.453 8 3 NT',
]


def test_d18(runner):
    """D18: where the raw host with the active unit selected away and back before every draw
    draws what the backend drew, and not what it drew without, Mesa drew with stale state."""
    check('D18 needs a unit or texture-matrix selection',
          dt.with_unit_reselected(seq('Rect 0 0 1 1 | e=0', 'Rect 0 0 1 1 | e=0')), None)
    text = '\n'.join(D18_SEQ)
    raw = runner.replay('raw', [text])[0].get(0)
    again = runner.replay('raw', [text], ['--reselect-unit'])[0].get(0)
    pair = runner.replay('raw', [text.replace('\nSphere', '\nActiveTexture 0\nActiveTexture 1\nSphere')])[0].get(0)
    unrotated = runner.replay('raw', [text.replace('\nRotatef -23.97', '\nRotatef 0')])[0].get(0)
    moved = runner.replay('raw', [text.replace('Sphere 0.033', 'Sphere 0.083')], ['--reselect-unit'])[0].get(0)
    check('D18 control: on Mesa unit 1\'s glRotatef changes how unit 0 is sampled (GL 1.3 2.10.2: '
          'each unit has its own texture matrix)', raw.image != again.image and
          again.image == unrotated.image, True)
    check('D18 control: --reselect-unit draws what an ActiveTexture pair before the draw draws',
          again.image == pair.image, True)
    check_rule(runner, 'd18', raw, text, 'layer', again,
               'what the host draws with the unit reselected', moved)


def test_d19():
    """D19: a draw with an enabled cube map whose BASE_LEVEL is above its MAX_LEVEL and which is
    not cube complete (the native run's notes); its note is no D1 note."""
    draw = 'Prim GL_TRIANGLES V3f 3 0 0 0 1 0 0 0 1 0 | e=0'
    noted = with_notes(seq(draw), [(0, 'D19 unit=0')])
    check('D19 trigger from the note', dt.triggers(noted), {'D19': 0})
    check('D1 trigger from its note only', dt.triggers(with_notes(seq(draw), [(0, 'D1 unit=0')])),
          {'D1': 0})


# seed 89058 shrunk: one face at level 2, TEXTURE_BASE_LEVEL 2, then TEXTURE_MAX_LEVEL 0: not cube
# complete (GL 1.3 3.8.10), yet llvmpipe samples it for the sphere; without the MAX_LEVEL it does not
D19_SEQ = [
    'TexImage2D GL_TEXTURE_CUBE_MAP_POSITIVE_X 2 GL_RGBA 2 2 0 GL_RGBA GL_UNSIGNED_BYTE 624',
    'Enable GL_TEXTURE_CUBE_MAP',
    'MatrixMode GL_TEXTURE',
    'TexParameteri GL_TEXTURE_CUBE_MAP GL_TEXTURE_BASE_LEVEL 2',
    'TexParameteri GL_TEXTURE_CUBE_MAP GL_TEXTURE_MIN_FILTER GL_LINEAR',
    'Prim GL_TRIANGLE_FAN N3f+T3f+V3f 6 -0.996 0.997 0.434 -0.365 0.475 -0.124 0.213 0.618 0.534 0.791 -0.482 0.759 -0.359 0.835 0.886 0.631 -0.615 -0.190 -0.230 -0.977 -0.751 -0.228 0.767 0.725 0.258 0.578 -0.392 -0.202 0.089 0.606 -0.491 0.821 0.719 -0.893 -0.253 -0.286 -0.108 0.747 0.494 -0.225 -0.208 0.786 -0.899 -0.678 0.499 0.191 0.792 -0.133 0.141 0.070 -0.716 0.124 0.749 0.029',
    'TexParameteri GL_TEXTURE_CUBE_MAP GL_TEXTURE_MAX_LEVEL 0',
    'Translatef 0.421 -0.087 0.484',
    'Sphere 0.388 -0.008 -0.182 0.874 8 6 N',
]


def test_d19_host(runner):
    """D19 on the raw host: the note marks the draw after MAX_LEVEL < BASE_LEVEL, and Mesa draws
    that sphere otherwise than with MAX_LEVEL above BASE_LEVEL (both not cube complete)."""
    text = '\n'.join(D19_SEQ)
    raw = runner.replay('raw', [text], ['--notes'])[0].get(0)
    above = runner.replay('raw', [text.replace('MAX_LEVEL 0', 'MAX_LEVEL 5')], ['--notes'])[0].get(0)
    check('D19 note at the sphere only', [(k, n) for k, n in raw.notes], [(len(D19_SEQ) - 1, 'D19 unit=0')])
    check('D19 no note with MAX_LEVEL above BASE_LEVEL', above.notes, [])
    check('D19 control: Mesa draws the incomplete cube otherwise when MAX_LEVEL < BASE_LEVEL',
          raw.image != above.image, True)


def test_d16():
    """D16: a glPushMatrix (glPopMatrix) of the texture matrix right after a change of it that
    followed a draw; the image divergence is excused where native agrees with B."""
    quad = 'Prim GL_QUADS N3f+V3f 4 ' + ' '.join(['0.1'] * 24) + ' | e=0'
    body = ['MatrixMode GL_TEXTURE | e=0', quad, 'Rotatef 30 0 0 1 | e=0', 'PushMatrix | e=0',
            'Rect -0.5 -0.5 0.5 0.5 | e=0']
    at = lambda *ops: dt.triggers(seq(*ops)).get('D16')
    check('D16 trigger: draw, texture-matrix change, push', at(*body), 3)
    check('D16 trigger: ... or a pop', at(*body[:3], 'PopMatrix | e=0', body[4]), 3)
    check('D16 trigger: not without a draw before the change', at(*body[:1], *body[2:]), None)
    check('D16 trigger: not on the modelview matrix',
          at('MatrixMode GL_MODELVIEW | e=0', *body[1:]), None)
    check('D16 trigger: not a push before the change',
          at(body[0], quad, 'PushMatrix | e=0', 'Rotatef 30 0 0 1 | e=0', body[4]), None)
    check('D16 trigger: not a draw between the change and the push',
          at(*body[:3], quad, *body[3:]), None)
    check('D16 trigger: not compiled into a list',
          at(body[0], quad, 'NewList 1 GL_COMPILE | e=0', *body[2:4], 'EndList | e=0'), None)
    dark, light = bytes([10, 10, 10, 255]) * 1024, bytes([200, 200, 200, 255]) * 1024
    mask = bytes([20, 20, 20, 255]) * 1024

    def image(ops, img):
        s = seq(*ops)
        s.image = img
        return s
    cls = lambda ops, native: dt.classify('image', image(ops, dark), image(ops, light),
                                           image(ops, native), (mask, mask, mask))
    check('D16: native agrees with B', cls(body, light), 'host-deviation:D16')
    check('D16 excuses no divergence native does not share', cls(body, dark), 'backend')
    check('D16 needs the push', cls(body[:3] + body[4:], light), 'layer')


def test_d16_host(runner):
    """D16 on the raw host: the glPushMatrix changes the next draw's texture coordinates."""
    lines = [l for l in open(os.path.join(HERE, 'regress', 'mesa-texture-matrix-push-stale.seq'))
             .read().splitlines() if l and not l.startswith('#')]
    got = [runner.replay('raw', ['\n'.join(t)])[0].get(0) for t in (
        lines, [l for l in lines if l != 'PushMatrix'],
        [l for l in lines if l not in ('Rotatef -98.62 -0.209 -0.978 0.602', 'PushMatrix')])]
    imgs = [g.image if g else None for g in got]
    check('D16 on the host: the push makes the draw ignore the rotation (Mesa still has it)',
          (imgs[0] != imgs[1], imgs[0] == imgs[2]), (True, True))


def test_seamless_trigger():
    """The seamless band is computed for a sequence with glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS)."""
    check('seamless trigger: the enable', dt.enables_seamless(
        seq('Enable GL_TEXTURE_CUBE_MAP_SEAMLESS | e=0')), True)
    check('seamless trigger: the enable by value', dt.enables_seamless(seq('Enable 0x884F | e=0')),
          True)
    check('seamless trigger: not a query or a disable', dt.enables_seamless(
        seq('IsEnabled GL_TEXTURE_CUBE_MAP_SEAMLESS | e=0 v=0',
            'Disable GL_TEXTURE_CUBE_MAP_SEAMLESS | e=0')), False)


# seed 4624's shrink (regress/clip-seamless-band-2x2-faces.seq) with 8x8 faces: a narrow band
SEAMLESS = ['Enable GL_TEXTURE_CUBE_MAP',
            'TexParameteri GL_TEXTURE_CUBE_MAP GL_TEXTURE_MIN_FILTER GL_LINEAR',
            'TexParameteri GL_TEXTURE_CUBE_MAP GL_TEXTURE_MAG_FILTER GL_LINEAR',
            'TexParameteri GL_TEXTURE_CUBE_MAP GL_TEXTURE_WRAP_S GL_CLAMP_TO_EDGE',
            'TexParameteri GL_TEXTURE_CUBE_MAP GL_TEXTURE_WRAP_T GL_CLAMP_TO_EDGE',
            'Enable GL_TEXTURE_CUBE_MAP_SEAMLESS'] + [
    'TexImage2D GL_TEXTURE_CUBE_MAP_%s 0 GL_RGBA 8 8 0 GL_RGBA GL_UNSIGNED_BYTE %d' % (f, p)
    for f, p in (('POSITIVE_X', 255), ('NEGATIVE_X', 156), ('POSITIVE_Y', 551),
                 ('NEGATIVE_Y', 120), ('POSITIVE_Z', 596), ('NEGATIVE_Z', 892))] + [
    'Prim GL_TRIANGLE_STRIP N3f+T3fv+C3f+V3f 3 -0.684 -0.265 0.673 -0.685 0.032 0.414 0.671 0.373 '
    '0.978 0.154 -0.586 0.100 -0.471 0.077 0.830 0.572 0.913 0.146 0.451 0.988 0.417 0.408 0.456 '
    '0.250 -0.066 -0.048 0.237 0.174 0.658 0.781 0.041 0.838 0.281 -0.686 -0.134 0.865']


def test_seamless_band(runner):
    """The image rule's seamless band: a pixel that the raw host draws otherwise with seamless
    filtering kept off (--no-seamless) is excused where B draws what that run draws (each face
    filtered on its own, as clip does); not where B draws anything else, in the band or away
    from it, and nowhere when seamless filtering changes nothing (NEAREST)."""
    def runs(lines):
        text = '\n'.join(lines)
        return [runner.replay('raw', [text], x)[0].get(0).image
                for x in ([], ['--no-seamless'], ['--mask'], ['--mask', '--no-seamless'])]

    def altered(img, masks, where):
        """img with one covered pixel where where(x, y), not at a face boundary, inverted."""
        for y in range(32):
            for x in range(32):
                if (dt.px(masks[0], x, y)[3] and where(x, y) and
                        not any(dt.seam_at(m, x, y) for m in masks)):
                    o, out = 4 * (y * 32 + x), bytearray(img)
                    out[o:o + 3] = bytes(255 - c for c in img[o:o + 3])
                    return bytes(out)
        return None

    def fails_once(raw, bad, masks, flat):
        got = dt.image_verdict(raw, bad, masks, flat) if bad else (None, 'no such pixel')
        return got[0], ', 1 other' in got[1]

    raw, flat, mask, mflat = runs(SEAMLESS)
    masks = (mask, mflat)           # B's mask: each face on its own, as clip draws it
    moved = lambda x, y: not dt.near(dt.px(raw, x, y), dt.px(flat, x, y), dt.TOL)
    check('seamless band control: Mesa filters across faces (the image changes with --no-seamless)',
          raw != flat, True)
    ok, summary = dt.image_verdict(raw, flat, masks, flat)
    band = re.search(r'(\d+) differ .*: (\d+) at seams, of them (\d+) in the seamless band', summary)
    check('seamless band: each face filtered on its own is excused, the band counted apart',
          (ok, band and int(band.group(3)) > 0), (True, True))
    check('seamless band: ... and is not by the face-boundary rule alone (the test can fail)',
          dt.image_verdict(raw, flat, masks)[0], False)
    check('seamless band excuses no other value in the band',
          fails_once(raw, altered(flat, masks, moved), masks, flat), (False, True))
    check('seamless band excuses no difference away from it',
          fails_once(raw, altered(flat, masks, lambda x, y: not moved(x, y)), masks, flat),
          (False, True))
    nearest = [l.replace('GL_LINEAR', 'GL_NEAREST') for l in SEAMLESS]
    raw, flat, mask, mflat = runs(nearest)
    check('seamless band: none under NEAREST filtering (seamless changes nothing there)',
          raw == flat, True)
    check('seamless band: under NEAREST a difference inside a face still fails',
          fails_once(raw, altered(raw, (mask, mflat), lambda x, y: True), (mask, mflat), flat),
          (False, True))
    ops = ['Enable GL_TEXTURE_CUBE_MAP_SEAMLESS', 'IsEnabled GL_TEXTURE_CUBE_MAP_SEAMLESS',
           'Disable GL_TEXTURE_CUBE_MAP_SEAMLESS', 'NewList 1 GL_COMPILE',
           'Enable GL_TEXTURE_CUBE_MAP_SEAMLESS', 'EndList', 'CallList 1',
           'IsEnabled GL_TEXTURE_CUBE_MAP_SEAMLESS', 'Enable 0x1234']
    got = [runner.replay('raw', ['\n'.join(ops)], x + ['--no-image'])[0].get(0)
           for x in ([], ['--no-seamless'])]
    res = [None if s is None else [r for _, _, r in s.ops] for s in got]
    check('--no-seamless: the enables\' results are kept (executed, in a list, called), the '
          'state stays off', res, [['e=0', 'e=0 v=1', 'e=0', 'e=0', 'e=0', 'e=0', 'e=0', 'e=0 v=1',
                                    'e=INVALID_ENUM'],
                                   ['e=0', 'e=0 v=0', 'e=0', 'e=0', 'e=0', 'e=0', 'e=0', 'e=0 v=0',
                                    'e=INVALID_ENUM']])


def test_d20_queried():
    """D20's re-run text: the current values queried before every PopAttrib outside lists."""
    pop = seq('PushAttrib GL_CURRENT_BIT | e=0', 'Color4f 1 0 0 1 | e=0', 'PopAttrib | e=0',
              'NewList 1 GL_COMPILE | e=0', 'PopAttrib | e=0', 'EndList | e=0')
    check('D20 queries before the PopAttrib executed, none in the list compiled',
          dt.with_current_queried(pop).splitlines(),
          ['PushAttrib GL_CURRENT_BIT', 'Color4f 1 0 0 1'] + list(dt.CURRENT_QUERIES) +
          ['PopAttrib', 'NewList 1 GL_COMPILE', 'PopAttrib', 'EndList'])
    check('D20 needs a PopAttrib', dt.with_current_queried(seq('Rect 0 0 1 1 | e=0')), None)


# seed 61781 shrunk: a TexParameteri, then a colour, inside a PushAttrib(ALL_ATTRIB_BITS) frame;
# llvmpipe draws the sphere after PopAttrib with that colour, and with a glGetFloatv before the
# PopAttrib with the restored one (GL 1.3 6.1.15), as without the colour
D20_SEQ = [
    'PushAttrib GL_ALL_ATTRIB_BITS',
    'TexParameteri GL_TEXTURE_CUBE_MAP GL_TEXTURE_WRAP_T GL_CLAMP_TO_EDGE',
    'Color4f 0.177 0.359 0.859 0.571',
    'PopAttrib',
    'Sphere 0.153 0.109 -0.352 0.742 7 3 N',
]


def test_d20(runner):
    """D20: where the raw host with the current values queried before each PopAttrib draws what
    the backend drew, and not what it drew without, Mesa's PopAttrib kept a colour."""
    text = '\n'.join(D20_SEQ)
    raw = runner.replay('raw', [text])[0].get(0)
    again = runner.replay('raw', [dt.with_current_queried(raw)])[0].get(0)
    uncoloured = runner.replay('raw', [text.replace('Color4f 0.177 0.359 0.859 0.571\n', '')])[0].get(0)
    moved = runner.replay('raw', [dt.with_current_queried(raw).replace('Sphere 0.153', 'Sphere 0.203')])[0].get(0)
    check('D20 control: on Mesa a query before PopAttrib changes the picture (GL 1.3 6.1: a query '
          'changes no state), to the one without the colour (6.1.15: PopAttrib restores it)',
          raw.image != again.image and again.image == uncoloured.image, True)
    check_rule(runner, 'd20', raw, text, 'backend', again,
               'what the host draws with the colour queried', moved)


def test_d21_untextured():
    """D21's re-run text: Untextured/Retextured around each op the INC notes name."""
    s = with_notes(seq('Enable GL_TEXTURE_CUBE_MAP | e=0', 'Rect 0 0 1 1 | e=0', 'Rect 0 0 1 1 | e=0'),
                   [(2, 'INC unit=1'), (2, 'D1 unit=0')])
    listed = with_notes(seq('NewList 1 GL_COMPILE_AND_EXECUTE | e=0', 'Rect 0 0 1 1 | e=0',
                            'EndList | e=0', 'Rect 0 0 1 1 | e=0'), [(1, 'INC unit=0'), (3, 'INC unit=0')])
    check('D21 untextures no draw in a list being compiled',
          dt.with_incomplete_untextured(listed, listed.notes).splitlines()[-3:],
          ['Untextured 0', 'Rect 0 0 1 1', 'Retextured 0'])
    check('D21 untextures the noted unit for the noted draw only',
          dt.with_incomplete_untextured(s, s.notes).splitlines(),
          ['Enable GL_TEXTURE_CUBE_MAP', 'Rect 0 0 1 1', 'Untextured 1', 'Rect 0 0 1 1', 'Retextured 1'])
    check('D21 needs an INC note', dt.with_incomplete_untextured(s, [(2, 'D1 unit=0')]), None)


# seed 12969 shrunk (div10): five 8x8 faces and a 10x10 one with a border of 1 (EXT_texture_cube_map:
# faces of one border and size, else not cube complete), an array draw in a COMPILE_AND_EXECUTE list:
# llvmpipe drops the border and samples the cube; native passes the list through
D21_SEQ = [
    'TexImage2D GL_TEXTURE_CUBE_MAP_NEGATIVE_X 0 GL_RGBA 8 8 0 GL_RGBA GL_UNSIGNED_BYTE 77',
    'TexImage2D GL_TEXTURE_CUBE_MAP_POSITIVE_Y 0 GL_RGBA 8 8 0 GL_RGBA GL_UNSIGNED_BYTE 257',
    'TexImage2D GL_TEXTURE_CUBE_MAP_NEGATIVE_Y 0 GL_RGBA 8 8 0 GL_RGBA GL_UNSIGNED_BYTE 375',
    'TexImage2D GL_TEXTURE_CUBE_MAP_POSITIVE_Z 0 GL_RGBA 8 8 0 GL_RGBA GL_UNSIGNED_BYTE 987',
    'TexImage2D GL_TEXTURE_CUBE_MAP_NEGATIVE_Z 0 GL_RGBA 8 8 0 GL_RGBA GL_UNSIGNED_BYTE 593',
    'TexParameteri GL_TEXTURE_CUBE_MAP GL_TEXTURE_MIN_FILTER GL_NEAREST',
    'TexParameteri GL_TEXTURE_CUBE_MAP GL_TEXTURE_MAG_FILTER GL_NEAREST',
    'TexParameteri GL_TEXTURE_CUBE_MAP GL_TEXTURE_WRAP_S GL_CLAMP_TO_EDGE',
    'TexParameteri GL_TEXTURE_CUBE_MAP GL_TEXTURE_WRAP_T GL_CLAMP_TO_EDGE',
    'Enable GL_TEXTURE_CUBE_MAP',
    'TexImage2D GL_TEXTURE_CUBE_MAP_POSITIVE_X 0 GL_RGBA 10 10 1 GL_RGBA GL_UNSIGNED_BYTE 288',
    'NewList 3 GL_COMPILE_AND_EXECUTE',
    'Arrays DrawArrays GL_TRIANGLES 5 VNT1 7873255',
]


def test_d21(runner):
    """D21 (needs native for the notes): where the raw host, with the incomplete cube's unit
    untextured for the draw, draws what the backend drew, Mesa sampled an incomplete cube."""
    text = '\n'.join(D21_SEQ)
    noted = runner.replay('native', [text], ['--incomplete-notes'])[0].get(0)
    rawnoted = runner.replay('raw', [text], ['--incomplete-notes'])[0].get(0)
    check('D21 note from native at the draw in the COMPILE_AND_EXECUTE list',
          noted.notes, [(len(D21_SEQ) - 1, 'INC unit=0')])
    check('D21 control: the raw host reports the bordered cube complete (no note)', rawnoted.notes, [])
    raw = runner.replay('raw', [text])[0].get(0)
    check('D21 untextures no draw while a list is compiled (the pair would be compiled too)',
          dt.with_incomplete_untextured(raw, noted.notes), None)
    direct = runner.replay('native', [dt.lists_direct(raw)], ['--incomplete-notes'])[0].get(0)
    untextured = dt.with_incomplete_untextured(direct, direct.notes)
    again = runner.replay('raw', [untextured])[0].get(0)
    disabled = runner.replay('raw', [text.replace('Enable GL_TEXTURE_CUBE_MAP', 'Disable GL_TEXTURE_CUBE_MAP')])[0].get(0)
    moved = runner.replay('raw', [untextured.replace('5 VNT1 7873255', '5 VNT1 7873256')])[0].get(0)
    check('D21 control: Mesa samples the cube (its picture is not the untextured one), and the '
          're-run draws as with the cube disabled', raw.image != again.image and
          again.image == disabled.image, True)
    check_rule(runner, 'd21', raw, text, 'three-way', again,
               'what the host draws with the unit untextured', moved)


def test_d22_composite():
    """D22's composite: a pixel replaced only where a jittered run that stays within JITTER_MAX
    pixels of the raw picture draws it as the backend."""
    def img(changes=()):
        b = bytearray(32 * 32 * 4)
        for x, y, v in changes:
            b[4 * (y * 32 + x):4 * (y * 32 + x) + 4] = bytes([v, v, v, 255])
        return bytes(b)
    raw, other = img(), img([(3, 4, 200)])
    check('D22 takes a pixel a jittered run draws as the backend',
          dt.jitter_composite(raw, other, [img(), img([(3, 4, 200)])]) == other, True)
    check('D22 takes nothing from a run that changes too many pixels',
          dt.jitter_composite(raw, other, [img([(3, 4, 200)] + [(k, 9, 50) for k in range(dt.JITTER_MAX)])]), None)
    check('D22 takes nothing when no run draws the backend\'s value',
          dt.jitter_composite(raw, other, [img([(3, 4, 100)])]), None)
    # two faces, x < 16 and x >= 16: a seam along x = 15, 16 (seed 9683: many lookups lie on
    # face edges, and each rotation moves 9-46 pixels, most of them there)
    mask = bytearray(32 * 32 * 4)
    for y in range(32):
        for x in range(32):
            mask[4 * (y * 32 + x):4 * (y * 32 + x) + 4] = bytes([20 if x < 16 else 36, 0, 0, 255])
    seams = [(x, k, 50) for k in range(dt.JITTER_MAX) for x in (15, 16)]
    check('D22: a run\'s changes at face seams do not count against JITTER_MAX',
          dt.jitter_composite(raw, other, [img([(3, 4, 200)] + seams)], (bytes(mask), bytes(mask)))
          == other, True)
    check('D22: without the masks they do', dt.jitter_composite(raw, other, [img([(3, 4, 200)] + seams)]),
          None)


# seed 24928 shrunk (div10): a GL_LINE_LOOP with per-vertex colours in a COMPILE_AND_EXECUTE list
# (left open: the executor ends it), then a sphere: llvmpipe draws the sphere with the loop's first
# colour; given the loop directly and the list compiled with GL_COMPILE, with its last (GL 1.3 2.7)
D23_SEQ = [
    'NewList 1 GL_COMPILE_AND_EXECUTE',
    'Prim GL_LINE_LOOP N3fv+C4ub+V3f 4 -0.402 -0.101 0.497 0.849 0.575 0.432 0.687 0.294 0.802 -0.844 0.201 0.181 -0.749 0.993 0.530 0.027 0.112 -0.520 -0.772 -0.275 0.687 0.285 -0.359 0.241 0.767 0.460 0.722 -0.256 -0.960 -0.615 0.891 -0.065 -0.116 0.162 0.617 0.350 0.654 -0.358 0.803 0.358',
    'TexParameteri GL_TEXTURE_CUBE_MAP GL_TEXTURE_WRAP_R GL_CLAMP_TO_EDGE',
    'Sphere 0.168 0.218 -0.221 0.648 12 4 N',
]


def test_d23(runner):
    """D23: where the raw host, given the COMPILE_AND_EXECUTE list's commands directly (and the
    list compiled with GL_COMPILE), draws what the backend drew, and not what the list drew."""
    text = '\n'.join(D23_SEQ)
    raw = runner.replay('raw', [text])[0].get(0)
    direct = dt.lists_direct(raw)
    check('D23 re-run text: the commands given, then the list (left open) compiled from them',
          direct.splitlines(), D23_SEQ[1:] + ['NewList 1 GL_COMPILE'] + D23_SEQ[1:])
    again = runner.replay('raw', [direct])[0].get(0)
    unlisted = runner.replay('raw', ['\n'.join(D23_SEQ[1:])])[0].get(0)
    moved = runner.replay('raw', [direct.replace('Sphere 0.168', 'Sphere 0.218')])[0].get(0)
    check('D23 control: on Mesa the COMPILE_AND_EXECUTE list draws otherwise than its commands '
          'given directly (GL 1.3 5.4), which draw as without any list',
          raw.image != again.image and again.image == unlisted.image, True)
    check_rule(runner, 'd23', raw, text, 'backend', again,
               'what the host draws given the commands directly', moved)


# seed 75182 shrunk (keeping D24): Mesa draws the triangles after the list call in the colour the
# executor set back after the list's array draw, not in the line's last colour (GL 1.3 2.7); given
# directly the list's quads are split along 0-2, through a list (and through clip) along 1-3
D24_SEQ = [
    'NewList 2 GL_COMPILE',
    'Arrays DrawArrays GL_QUADS 22 VNTC1 370086720',
    'Prim GL_LINES C4ub+M4f1+V3f 2 0.156 0.364 0.349 0.254 -0.035 -0.531 -0.026 0.818 -0.423 0.132 0.656 0.569 0.328 0.471 0.696 0.283 -0.750 -0.430 0.665 -0.313 -0.187 0.454',
    'EndList',
    'CallList 2',
    'Arrays DrawArrays GL_TRIANGLES 22 VN 77943052',
]


def test_d24(runner):
    """D24: where the raw host, given the lists' commands directly with each called draw in a
    list of its own (its compiled values pinned, incomplete primitives whole), draws what the
    backend drew, and not what it drew through the lists, the difference is Mesa's lists."""
    text = '\n'.join(D24_SEQ)
    raw = runner.replay('raw', [text])[0].get(0)
    at = dt.compiled_arrays(raw)
    probe = runner.replay('raw', [dt.pin_probe_text(raw, at)], ['--no-image'])[0].get(0)
    wrapped = dt.lists_wrapped(dt.pinned_seq(raw, at, probe))
    again = runner.replay('raw', [wrapped], ['--whole-prims'])[0].get(0)
    inlined = runner.replay('raw', [dt.inline_lists(raw)])[0].get(0)
    moved = runner.replay('raw', [wrapped.replace('VN 77943052', 'VN 77943053')],
                          ['--whole-prims'])[0].get(0)
    check('D24 control: on Mesa the list draws otherwise than its draws in lists of their own',
          raw.image != again.image, True)
    check('D24 control: given directly (D15), the list\'s quads are split otherwise',
          inlined.image != again.image and inlined.image != raw.image, True)
    check_rule(runner, 'd24', raw, text, 'backend', again,
               'what its draws in lists of their own draw', moved, drew='the lists drew',
               also=('layer', 'three-way'))


def test_whole_prims(runner):
    """--whole-prims leaves out what GL 1.3 2.6.1 ignores: given directly, a GL_QUADS draw of 6
    vertices draws what its first 4 draw; in a list Mesa joins the 2 ignored ones to the next."""
    quads = ['Arrays MultiDrawArrays GL_QUADS 12 VC 324105871']
    whole = ['Arrays MultiDrawArrays GL_QUADS 8 VC 324105871']   # counts 4 and 4, firsts 0 and 4
    listed = ['NewList 1 GL_COMPILE'] + quads + ['EndList', 'CallList 1']
    got = runner.replay('raw', ['\n'.join(quads), '\n'.join(whole), '\n'.join(listed)])[0]
    trimmed = runner.replay('raw', ['\n'.join(listed)], ['--whole-prims'])[0].get(0)
    check('given directly, counts 6 and 6 draw what 4 and 4 draw (GL 1.3 2.6.1)',
          got[0].image == got[1].image, True)
    check('Mesa finding: in a list, counts 6 and 6 draw otherwise (the ignored vertices joined)',
          got[2].image != got[1].image, True)
    wl = runner.replay('raw', ['\n'.join(['NewList 1 GL_COMPILE'] + whole + ['EndList', 'CallList 1'])])[0]
    check('--whole-prims: in a list, counts 6 and 6 then draw what 4 and 4 draw there',
          trimmed.image == wl[0].image, True)


def test_d22_host(runner):
    """D22 on the raw host (seed 94054 shrunk, regress/mesa-texel-edge-lookup-rounding.seq): the
    calls with no angle change nothing; one rotation draws the outline pixel as clip does and
    changes no other pixel; the composite excuses that picture and no moved sphere."""
    path = os.path.join(HERE, 'regress', 'mesa-texel-edge-lookup-rounding.seq')
    text = ''.join(l for l in open(path) if not l.startswith('#'))
    raw = runner.replay('raw', [text])[0].get(0)
    runs = {a: runner.replay('raw', [text], ['--tex-jitter', a])[0].get(0).image
            for a in dt.JITTER_AXES + ('0', 'm0')}
    check('D22 control: the jitter calls without an angle change no pixel',
          [len(dt.differing(raw.image, runs[a])) for a in ('0', 'm0')], [0, 0])
    changed = {a: dt.differing(raw.image, runs[a]) for a in dt.JITTER_AXES}
    check('D22 control: each rotation changes at most one pixel of the sphere (GL 1.3 2.1.1)',
          max(len(c) for c in changed.values()) <= 1 and any(changed.values()), True)
    a = next(a for a in dt.JITTER_AXES if changed[a])
    judge = dt.Judge(runner, 'clip')
    mask = judge.aux('raw', [('text', text)], ['--mask'])[0].image
    moved = runner.replay('raw', [text.replace('Sphere 0.210', 'Sphere 0.260')])[0].get(0).image
    def cls(other):
        out = [('backend', 'image', '')]
        judge.d22(out, [raw], [dt.Seq(0) if other is None else type('S', (), {'image': other})()],
                  {0: (mask, mask)})
        return out[0][0]
    check('D22: a backend that draws the rotated run\'s pixel', cls(runs[a]), 'host-deviation:D22')
    wrong = bytearray(runs[a])
    x, y = changed[a][0]
    wrong[4 * (y * 32 + x)] ^= 0x80
    check('D22 excuses no other value at that pixel', cls(bytes(wrong)), 'backend')
    check('D22 excuses no moved sphere', cls(moved), 'backend')


def runner_for(exe):
    import argparse
    a = argparse.Namespace(exe=exe, launcher='', driver='llvmpipe', seq_timeout=30,
                           gen_args=['--exact-filtering', '--generator', '2'], timeout=300,
                           batch=50, preload=None,
                           fault=None, exact_filtering=True)
    return dt.Runner(a)


def test_profile_check(runner):
    """dt_profile.c: the draws at which a cube map is sampled outside the profile."""
    def at(lines):
        v = dt.Profile(runner, lines, log=lambda m: None).base
        return None if v is None else sorted(k for k, _ in v)

    good = CUBE + EXACT + ENABLE + DRAW
    draw = len(good) - 1
    check('profile: the four parameters, then the draw', at(good), [])
    check('profile: WRAP_T left at REPEAT', at(CUBE + EXACT[:3] + ENABLE + DRAW), [draw - 1])
    check('profile: MIN NEAREST, MAG LINEAR',
          at(CUBE + [EXACT[0].replace('GL_LINEAR', 'GL_NEAREST')] + EXACT[1:] + ENABLE + DRAW),
          [draw])
    check('profile: an incomplete cube is not sampled (a face missing, defaults)',
          at(CUBE[:-1] + ENABLE + DRAW), [])
    # MIN_FILTER LINEAR alone makes the cube complete, sampled with the default REPEAT wrap
    linear = EXACT[:1]
    compiled = CUBE + linear + ['NewList 1 GL_COMPILE'] + EXACT + ['EndList'] + ENABLE + DRAW
    check('profile: parameters compiled into a list, not called', at(compiled),
          [len(compiled) - 1])
    check('profile: ... and called before the draw',
          at(CUBE + linear + ['NewList 1 GL_COMPILE'] + EXACT + ['EndList', 'CallList 1'] +
             ENABLE + DRAW), [])
    check('profile: ... COMPILE_AND_EXECUTE runs them',
          at(CUBE + linear + ['NewList 1 GL_COMPILE_AND_EXECUTE'] + EXACT + ['EndList'] + ENABLE +
             DRAW), [])
    inlist = (good[:-1] + ['NewList 2 GL_COMPILE', 'BindTexture GL_TEXTURE_CUBE_MAP 2'] +
              CUBE[1:] + linear + DRAW + ['EndList', 'CallList 2'])
    check('profile: a draw inside a list, after the list binds an unconfigured cube',
          at(inlist), [len(inlist) - 1])
    pushed = good[:-1] + ['PushAttrib GL_TEXTURE_BIT', 'BindTexture GL_TEXTURE_CUBE_MAP 2'] + \
        CUBE[1:] + linear + ['PopAttrib'] + DRAW
    check('profile: PopAttrib brings the configured cube back', at(pushed), [])
    check('profile: ... without it the new cube is sampled with its defaults',
          at([l for l in pushed if l != 'PopAttrib']), [len(pushed) - 2])


def test_profile_shrink(runner):
    """A shrink under the profile stays inside it.  The stand-in divergence: the real one
    needs the bug line with the whole cube sampled; a Mesa-like one shows whenever a cube is
    sampled outside the profile, with fewer lines (no MAG or wrap parameters)."""
    lines = CUBE + EXACT + ENABLE + ['Rotatef 10 0 0 1'] + DRAW
    profile = dt.Profile(runner, lines, log=lambda m: None)
    needs = set(range(1, 7)) | {7, 11, 12, 13}     # faces, MIN, the enable, the bug, the draw

    def fails(cands):
        outside = profile.violations(cands)
        for i, c in enumerate(cands):
            if needs <= set(c) or (outside[i] and len(outside[i]) > 0):
                return i
        return None

    free = dt.ddmin(list(range(len(lines))), fails, lambda m: None)
    kept = dt.ddmin(list(range(len(lines))), fails, lambda m: None, profile.admissible)
    check('shrink without the profile ends outside it (the test can fail)',
          bool(profile.violations([free])[0]), True)
    check('shrink under the profile: no cube sampled outside it',
          profile.violations([kept])[0], set())
    check('shrink under the profile keeps the real divergence', needs <= set(kept), True)
    check('shrink under the profile is 1-minimal among admissible candidates',
          [fails([kept[:i] + kept[i + 1:]]) is None or
           not profile.admissible([kept[:i] + kept[i + 1:]])[0] for i in range(len(kept))],
          [True] * len(kept))


def test_results_merge():
    """A long run goes in chunks (scripts/difftest --chunk): each chunk's results.tsv holds its
    counts and every divergent sequence; `report` adds them up, every seed kept."""
    import contextlib
    import io
    import tempfile
    a = (5, 'backend', 'image', '1 differ (max 9/255)\twith a tab', 'image:pixels')
    b = (7, 'host-deviation:D5', 12, 'EndList: raw "e=INVALID_OPERATION", other "e=0"',
         'EndList e=INVALID_OPERATION/e=0')
    c = (13, 'backend', 'image', '2 differ', 'image:pixels')
    with tempfile.TemporaryDirectory() as d:
        one, two = os.path.join(d, 'one.tsv'), os.path.join(d, 'two.tsv')
        dt.write_results(one, {'ok': 3, 'backend': 1, 'host-deviation:D5': 1}, [a, b], 2.0, 2)
        dt.write_results(two, {'ok': 4, 'backend': 1}, [c], 3.0, 2)
        got = dt.read_results(one)
        check('results.tsv keeps the counts', got[0], {'ok': 3, 'backend': 1, 'host-deviation:D5': 1})
        check('results.tsv keeps every divergence (op index as a number, tabs flattened)', got[1],
              [(5, 'backend', 'image', '1 differ (max 9/255) with a tab', 'image:pixels'), b])
        open(os.path.join(d, 'cut.tsv'), 'w').write('5\tbackend\timage\t...\n')
        check('a results.tsv without its counts line is not a finished run',
              dt.read_results(os.path.join(d, 'cut.tsv')), None)

        class A:
            files, backend, seeds_max = [one, two], 'clip', 0
        out = io.StringIO()
        with contextlib.redirect_stdout(out):
            rc = dt.cmd_report(A)
        text = out.getvalue()
        check('results.tsv names the generator', got[3], 2)
        check('report adds the chunks up', text.split(':')[0], '10 sequences of generator 2 in 5.0 s (500.0 ms each, raw and clip side by side)')
        check('report lists every seed of a kind across chunks', 'seeds: 5 13' in text, True)
        check('report fails on the layer\'s divergences', (rc, text.splitlines()[-1]),
              (1, 'FAIL: 2 diverging sequences'))
        A.files = [one, os.path.join(d, 'missing')]
        with contextlib.redirect_stdout(io.StringIO()) as out:
            rc = dt.cmd_report(A)
        check('report says which run is missing', ('incomplete: no finished run in %s' %
                                                   A.files[1]) in out.getvalue(), True)
        # a results.tsv of before the generator was named is generator 1's; a seed names a
        # sequence only with its generator, so runs of two generators are never merged
        old = os.path.join(d, 'old.tsv')
        with open(old, 'w') as f:
            f.write('# counts\t{"ok": 2}\t1.0\n')
        check('a results.tsv without a generator is of generator 1', dt.read_results(old)[3], 1)
        A.files = [one, old]
        with contextlib.redirect_stdout(io.StringIO()) as out:
            rc = dt.cmd_report(A)
        check('report refuses runs of two generators', (rc, 'generators 1, 2' in out.getvalue()),
              (2, True))


# seed 78028's shrunk reproducer (lead, stop 12), of generator 1: its lines, in order, are lines of
# generator 1's sequence 78028 (--exact-filtering), which is how a seed of the 10^5 run is replayed
SHRUNK_78028_G1 = '''TexParameteri GL_TEXTURE_CUBE_MAP GL_TEXTURE_MIN_FILTER GL_LINEAR
TexParameteri GL_TEXTURE_CUBE_MAP GL_TEXTURE_WRAP_S GL_CLAMP_TO_EDGE
TexParameteri GL_TEXTURE_CUBE_MAP GL_TEXTURE_WRAP_T GL_CLAMP_TO_EDGE
Enable GL_TEXTURE_CUBE_MAP
NewList 1 GL_COMPILE
Prim GL_POLYGON T3f+V3f 3 -0.028 0.299 0.528 0.072 0.034 0.856 0.825 0.143 0.836 -0.959 -0.454 0.593 -0.134 0.120 -0.549 -0.323 -0.171 -0.464
Arrays DrawArrays GL_QUADS 17 VN1 328142602
TexImage2D GL_TEXTURE_CUBE_MAP_POSITIVE_X 0 GL_RGBA 3 3 0 GL_RGBA GL_UNSIGNED_BYTE 99
TexImage2D GL_TEXTURE_CUBE_MAP_NEGATIVE_X 0 GL_RGBA 3 3 0 GL_RGBA GL_UNSIGNED_BYTE 180
TexImage2D GL_TEXTURE_CUBE_MAP_POSITIVE_Y 0 GL_RGBA 3 3 0 GL_RGBA GL_UNSIGNED_BYTE 632
TexImage2D GL_TEXTURE_CUBE_MAP_NEGATIVE_Y 0 GL_RGBA 3 3 0 GL_RGBA GL_UNSIGNED_BYTE 728
TexImage2D GL_TEXTURE_CUBE_MAP_POSITIVE_Z 0 GL_RGBA 3 3 0 GL_RGBA GL_UNSIGNED_BYTE 269
TexImage2D GL_TEXTURE_CUBE_MAP_NEGATIVE_Z 0 GL_RGBA 3 3 0 GL_RGBA GL_UNSIGNED_BYTE 684
EndList
CallList 1
BadInBegin GetIntegerv'''.splitlines()


def prim_polygons(line):
    """The quads (each of a strip) and polygons of 4 or more vertices of a Prim line, as lists
    of window-projected (x, y, z) points (x/w ...), or None for another op."""
    w = line.split()
    if w[0] != 'Prim' or w[1] not in ('GL_QUADS', 'GL_QUAD_STRIP', 'GL_POLYGON'):
        return None
    form = [(t[0], int(t[1])) for t in w[2].split('+') if len(t) >= 3 and t[1].isdigit()]
    nv, vals, per, pts = int(w[3]), [float(x) for x in w[4:]], sum(c for _, c in form), []
    for v in range(nv):
        off = v * per
        for letter, c in form:
            if letter == 'V':
                x = vals[off:off + c] + [0.0, 1.0][c - 2:] if c < 4 else vals[off:off + 4]
                pts.append([x[0] / x[3], x[1] / x[3], x[2] / x[3]])
            off += c
    if w[1] == 'GL_QUADS':
        return [pts[k:k + 4] for k in range(0, nv - 3, 4)]
    if w[1] == 'GL_QUAD_STRIP':
        return [[pts[2 * i], pts[2 * i + 1], pts[2 * i + 3], pts[2 * i + 2]] for i in range((nv - 2) // 2)]
    return [pts] if nv >= 4 else []


def non_positions(line):
    """A Prim line's words and numbers but its vertex positions."""
    w = line.split()
    form = [(t[0], int(t[1])) for t in w[2].split('+') if len(t) >= 3 and t[1].isdigit()]
    per, vals = sum(c for _, c in form), w[4:]
    keep = [l != 'V' for l, c in form for _ in range(c)] * int(w[3])
    return w[:4] + [v for v, k in zip(vals, keep) if k]


def planar_convex(p):
    """GL 1.3 2.6.1's polygon GL draws correctly: planar (every vertex within 1e-9 of the
    plane of three of them) and strictly convex in x, y (every turn the same way)."""
    import itertools
    sub = lambda a, b: [a[i] - b[i] for i in range(3)]
    cross = lambda a, b: [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
    dot = lambda a, b: sum(x * y for x, y in zip(a, b))
    n = next((c for a, b, d in itertools.combinations(p, 3)
              for c in [cross(sub(b, a), sub(d, a))] if dot(c, c) > 1e-12), None)
    if n is None or any(abs(dot(sub(q, p[0]), n)) > 1e-9 * dot(n, n) ** 0.5 for q in p):
        return False
    turns = [(p[(k + 1) % len(p)][0] - p[k][0]) * (p[(k + 2) % len(p)][1] - p[(k + 1) % len(p)][1]) -
             (p[(k + 1) % len(p)][1] - p[k][1]) * (p[(k + 2) % len(p)][0] - p[(k + 1) % len(p)][0])
             for k in range(len(p))]
    return all(t > 1e-7 for t in turns) or all(t < -1e-7 for t in turns)


def test_generators(exe):
    """README "Two generators": generator 2's quads and polygons are planar and convex, its
    sequences are generator 1's but for their positions, and generator 1 still gives the 10^5
    run's seeds."""
    import subprocess

    def gen(g, s, *extra):
        p = subprocess.run([exe, '--gen', '--generator', str(g), '--seed', str(s)] + list(extra),
                           capture_output=True, text=True)
        return p.stdout.splitlines(), p.returncode, p.stderr
    counts = {1: [0, 0], 2: [0, 0]}           # generator: [polygons, planar and convex]
    other_lines = quad_arrays = 0
    for s in range(1, 151):
        one, two = gen(1, s, '--exact-filtering')[0], gen(2, s, '--exact-filtering')[0]
        for g, lines in ((1, one), (2, two)):
            for l in lines:
                for poly in prim_polygons(l) or []:
                    counts[g][0] += 1
                    counts[g][1] += planar_convex(poly)
        for a, b in zip(one[2:], two[2:]):
            wa, wb = a.split(), b.split()
            if wa[:1] == ['Arrays'] and wa[2] == 'GL_QUADS':
                quad_arrays += b == a + ' convex'
            elif a != b and not (prim_polygons(a) and non_positions(a) == non_positions(b)):
                other_lines += 1
    check('generator 2: every quad and polygon of seeds 1..150 planar and convex',
          counts[2][0] > 150 and counts[2][0] == counts[2][1], True)
    check('generator 1: most of them are not (the undefined pictures it compared)',
          counts[1][1] < counts[1][0] // 10, True)
    check('generator 2 changes no other line than quad and polygon positions', other_lines, 0)
    check('generator 2 ends every Arrays GL_QUADS line in convex', quad_arrays > 25, True)
    lines, i = gen(1, 78028, '--exact-filtering')[0], 0
    for l in lines:
        i += i < len(SHRUNK_78028_G1) and l == SHRUNK_78028_G1[i]
    check('generator 1 still gives seed 78028 of the 10^5 run (its shrunk lines, in order)',
          i, len(SHRUNK_78028_G1))
    check('--gen names the generator', gen(2, 5)[0][1], '# generator: 2')
    _, rc, err = gen(3, 5)
    check('--generator 3 is refused with one error line', (rc, err.splitlines()[0]),
          (2, "cubeshim: error: cubeshim-difftest: --generator takes 1 or 2, not '3'"))


def test_d26_hull():
    """D26's geometry: the convex hull of a bow-tie quad's window vertices, which pixel centres
    lie in it, and the image with those pixels taken from the raw one."""
    h = dt.convex_hull([(8, 8), (24, 24), (24, 8), (8, 24)])
    check('D26: the bow-tie\'s hull is its four corners, counter-clockwise', h,
          [(8, 8), (24, 8), (24, 24), (8, 24)])
    check('D26: a centre inside the hull', dt.in_hull(h, 16.5, 20.5), True)
    check('D26: a centre on its edge counts', dt.in_hull(h, 8, 12.5), True)
    check('D26: a centre outside', dt.in_hull(h, 25.5, 16.5), False)
    raw, other = bytes(4 * 1024), bytes([255]) * 4096
    got = dt.without_hulls(raw, other, [h])
    check('D26: pixels in the hull taken from raw (16 x 16 centres)',
          sum(1 for i in range(1024) if got[4 * i:4 * i + 4] == raw[4 * i:4 * i + 4]), 256)


D26_SEQ = ['Prim GL_QUADS V2f 4 -0.5 -0.5 0.5 0.5 0.5 -0.5 -0.5 0.5',
           'Prim GL_QUADS V2f 4 0.6 -0.9 0.9 -0.9 0.9 -0.6 0.6 -0.6',
           'Rect 0.6 0.6 0.9 0.9']


def test_d26(runner):
    """D26: a picture that differs only within the hull of a quad that is not convex in the
    window is GL's undefined one; a difference elsewhere is not excused."""
    text = '\n'.join(D26_SEQ)
    judge = dt.Judge(runner, 'clip')
    raw = runner.replay('raw', [text])[0].get(0)
    hulls = dt.hull_polygons(judge.aux('raw', [('text', text)], ['--hulls', '--no-image'])[0])
    check('D26: --hulls notes the bow-tie quad only (not the convex quad, not the Rect)',
          hulls, [[(8.0, 8.0), (24.0, 8.0), (24.0, 24.0), (8.0, 24.0)]])
    mask = judge.aux('raw', [('text', text)], ['--mask'])[0].image

    def altered(x, y):
        b = bytearray(raw.image)
        b[4 * (32 * y + x):4 * (32 * y + x) + 4] = bytes([255, 0, 0, 255])
        return bytes(b)

    def cls(image):
        other = dt.Seq(0)
        other.image = image
        out = [('backend', 'image', '')]
        judge.d26(out, [raw], [other], {0: (mask, mask)})
        return out[0][0]
    check('D26: a pixel differing in the bow-tie\'s hull', cls(altered(16, 20)), 'host-deviation:D26')
    check('D26: a pixel differing in the convex quad', cls(altered(27, 3)), 'backend')
    check('D26: a pixel differing in the Rect', cls(altered(27, 27)), 'backend')


def test_d27(runner):
    """D27: where the raw host, given the COMPILE_AND_EXECUTE list's commands directly and
    flushed after every block, draws what the backend drew, and neither D23's nor D17's re-run
    alone does (seed 74865: a list's GL_QUADS and the Rect after them, merged into one draw)."""
    with open(os.path.join(HERE, 'regress', 'mesa-list-quads-merged-with-rect.seq')) as f:
        text = ''.join(l for l in f if not l.startswith('#'))
    raw = runner.replay('raw', [text])[0].get(0)
    direct = dt.lists_direct(raw)
    again = runner.replay('raw', [direct], ['--flush-ends'])[0].get(0)
    only_direct = runner.replay('raw', [direct])[0].get(0)
    only_flushed = runner.replay('raw', [text], ['--flush-ends'])[0].get(0)
    moved = runner.replay('raw', [direct.replace('Rect -0.308', 'Rect -0.258')],
                          ['--flush-ends'])[0].get(0)
    check('D27 control: given directly and flushed, Mesa draws otherwise than the list',
          raw.image != again.image, True)
    check('D27 control: neither given directly alone (D23) nor flushed alone (D17) does',
          (only_direct.image == raw.image, only_flushed.image == raw.image), (True, True))
    check_rule(runner, 'd27', raw, text, 'backend', again,
               'what the host draws given the commands directly and flushed', moved)


def main():
    test_d6()
    test_results_merge()
    test_d5_bad_in_begin()
    test_d7()
    test_d8()
    test_d9()
    test_d11()
    test_d10()
    test_d13_trigger()
    test_seamless_trigger()
    test_d16()
    test_d12()
    test_d14_refused()
    test_copied()
    test_d15_inline()
    test_d17_flushes()
    test_d19()
    test_lists_direct()
    test_d20_queried()
    test_d21_untextured()
    test_d22_composite()
    test_d24_wrapped()
    test_d25_unused_cube_modes()
    test_d24_pinned()
    test_d26_hull()
    if len(sys.argv) > 2 and sys.argv[1] == '--exe':
        runner = runner_for(sys.argv[2])
        test_generators(sys.argv[2])
        if len(sys.argv) > 4 and sys.argv[3] == '--launcher':
            runner.a.launcher = sys.argv[4]     # the rules that need cubeshim's backends
            test_native_direct(runner)
            test_d21(runner)
        test_d13(runner)
        test_seamless_band(runner)
        test_d16_host(runner)
        test_d7_notes(runner)
        test_d12_host(runner)
        test_d14(runner)
        test_d15(runner)
        test_d17(runner)
        test_d18(runner)
        test_d19_host(runner)
        test_d20(runner)
        test_d22_host(runner)
        test_d23(runner)
        test_d24(runner)
        test_whole_prims(runner)
        test_d26(runner)
        test_d27(runner)
        test_profile_check(runner)
        test_profile_shrink(runner)
    print('%d checks failed' % len(failures) if failures else 'PASS')
    return 1 if failures else 0


if __name__ == '__main__':
    sys.exit(main())
