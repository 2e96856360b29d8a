/* SPDX-License-Identifier: MIT */
/** \file geom_errors.c — the GL errors of the commands the geometry half answers itself.
 *
 * Run under the layer with every draw emulated (so these errors are the layer's own, not the
 * host's).  Each check quotes the rule from the GL 2.1 specification.
 */
#include "geom_test.h"

#include <stdio.h>

int main(void)
{
    struct geom_ctx ctx;
    if (!geom_ctx_create(&ctx, 32, 32, NULL))
        return 77;
    GLubyte idx[3] = { 0, 1, 2 };
    GLfloat v[4] = { 0, 0, 0, 1 };
    GLuint names[1] = { 1 };

    /* 2.6.3: "Begin ... INVALID_OPERATION if called between Begin and End"; "End ... without a
     * corresponding Begin"; an invalid mode is INVALID_ENUM.  GetError is not one of the
     * commands allowed between Begin and End either (its reference page: "INVALID_OPERATION
     * ... In this case, glGetError returns 0"): errors are read after End. */
    glBegin(GL_TRIANGLES);
    GEOM_EXPECT(glGetError() == GL_NO_ERROR);
    glEnd();
    GEOM_ERROR(GL_INVALID_OPERATION);
    glBegin(GL_TRIANGLES);
    glBegin(GL_POINTS);
    glEnd();
    GEOM_ERROR(GL_INVALID_OPERATION);
    glEnd();
    GEOM_ERROR(GL_INVALID_OPERATION);
    glBegin(0x1234);
    GEOM_ERROR(GL_INVALID_ENUM);

    /* 2.6.3: "Execution of ... DrawArrays, DrawElements, Rect ... NewList, GenLists, IsList,
     * DeleteLists, EvalMesh between Begin and End generates INVALID_OPERATION" (the commands
     * allowed there are the attributes, EvalCoord, EvalPoint, ArrayElement, Material,
     * EdgeFlag, CallList and CallLists). */
    glVertexPointer(4, GL_FLOAT, 0, v);
    glEnableClientState(GL_VERTEX_ARRAY);
    glBegin(GL_POINTS);
    glDrawArrays(GL_POINTS, 0, 1);
    glEnd();
    GEOM_ERROR(GL_INVALID_OPERATION);
    glBegin(GL_POINTS);
    glRectf(0, 0, 1, 1);
    glEnd();
    GEOM_ERROR(GL_INVALID_OPERATION);
    glBegin(GL_POINTS);
    glNewList(5, GL_COMPILE);
    glEnd();
    GEOM_ERROR(GL_INVALID_OPERATION);
    glBegin(GL_POINTS);
    GEOM_EXPECT(glGenLists(1) == 0);
    glEnd();
    GEOM_ERROR(GL_INVALID_OPERATION);
    glBegin(GL_POINTS);
    GEOM_EXPECT(!glIsList(1));
    glEnd();
    GEOM_ERROR(GL_INVALID_OPERATION);
    glBegin(GL_POINTS);
    glDeleteLists(1, 1);
    glEnd();
    GEOM_ERROR(GL_INVALID_OPERATION);
    glBegin(GL_POINTS);
    glEvalMesh1(GL_LINE, 0, 1);
    glEnd();
    GEOM_ERROR(GL_INVALID_OPERATION);
    glBegin(GL_POINTS);
    glCallList(1);
    glVertex2f(0, 0);
    glEnd();
    GEOM_ERROR(GL_NO_ERROR);

    /* 2.14.2: Material's pname must be one of the material properties. */
    glBegin(GL_POINTS);
    glMaterialfv(GL_FRONT, 0x1234, v);
    glEnd();
    GEOM_ERROR(GL_INVALID_ENUM);

    /* 2.8: "INVALID_ENUM if mode is not one of the ten primitive types"; "INVALID_VALUE if
     * count is negative"; DrawElements' type must be UNSIGNED_BYTE, _SHORT or _INT;
     * DrawRangeElements: "INVALID_VALUE if end < start". */
    glDrawArrays(0x1234, 0, 1);
    GEOM_ERROR(GL_INVALID_ENUM);
    glDrawArrays(GL_POINTS, 0, -1);
    GEOM_ERROR(GL_INVALID_VALUE);
    glDrawElements(GL_POINTS, 3, GL_FLOAT, idx);
    GEOM_ERROR(GL_INVALID_ENUM);
    glDrawRangeElements(GL_POINTS, 5, 2, 3, GL_UNSIGNED_BYTE, idx);
    GEOM_ERROR(GL_INVALID_VALUE);
    GLint first = 0;
    GLsizei count = 1;
    glMultiDrawArrays(GL_POINTS, &first, &count, -1);
    GEOM_ERROR(GL_INVALID_VALUE);
    glDisableClientState(GL_VERTEX_ARRAY);

    /* 5.1: EvalMesh1's mode is POINT or LINE, EvalMesh2's POINT, LINE or FILL. */
    glEvalMesh1(GL_FILL, 0, 1);
    GEOM_ERROR(GL_INVALID_ENUM);
    glEvalMesh2(GL_TRIANGLES, 0, 1, 0, 1);
    GEOM_ERROR(GL_INVALID_ENUM);

    /* 5.4: NewList: "INVALID_VALUE if list is zero", "INVALID_ENUM if mode is not COMPILE or
     * COMPILE_AND_EXECUTE", "INVALID_OPERATION if NewList is called while a display list is
     * being constructed"; EndList without NewList: INVALID_OPERATION; GenLists, DeleteLists
     * with a negative range: INVALID_VALUE; CallLists: n negative INVALID_VALUE, a type that
     * is not one of the ten INVALID_ENUM. */
    glNewList(0, GL_COMPILE);
    GEOM_ERROR(GL_INVALID_VALUE);
    glNewList(1, 0x1234);
    GEOM_ERROR(GL_INVALID_ENUM);
    glEndList();
    GEOM_ERROR(GL_INVALID_OPERATION);
    glNewList(7, GL_COMPILE);
    GLint index = 0, mode = 0;
    glGetIntegerv(GL_LIST_INDEX, &index);
    glGetIntegerv(GL_LIST_MODE, &mode);
    GEOM_EXPECT(index == 7 && mode == GL_COMPILE);
    glNewList(8, GL_COMPILE);
    GEOM_ERROR(GL_INVALID_OPERATION);
    glEndList();
    GEOM_ERROR(GL_NO_ERROR);
    GEOM_EXPECT(glIsList(7));
    GEOM_EXPECT(!glIsList(8));
    glGetIntegerv(GL_LIST_INDEX, &index);
    GEOM_EXPECT(index == 0);
    GEOM_EXPECT(glGenLists(-1) == 0);
    GEOM_ERROR(GL_INVALID_VALUE);
    GEOM_EXPECT(glGenLists(0) == 0);
    GEOM_ERROR(GL_NO_ERROR);
    glDeleteLists(1, -1);
    GEOM_ERROR(GL_INVALID_VALUE);
    glCallLists(-1, GL_UNSIGNED_INT, names);
    GEOM_ERROR(GL_INVALID_VALUE);
    glCallLists(1, 0x1234, names);
    GEOM_ERROR(GL_INVALID_ENUM);
    glCallList(12345);                         /* not a list: nothing, no error */
    GEOM_ERROR(GL_NO_ERROR);

    geom_ctx_destroy(&ctx);
    if (geom_failures)
        fprintf(stderr, "%d failures\n", geom_failures);
    return geom_failures ? 1 : 0;
}
