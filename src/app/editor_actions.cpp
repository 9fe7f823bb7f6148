#include "editor_actions.h"

#include "import/model_import.h"

#include <QAction>
#include <QActionGroup>
#include <QIcon>
#include <QUndoStack>

namespace fdp {

namespace {

// The icon, shortcuts, tooltip (naming the first shortcut) and status tip every action has.
QAction* decorate(QAction* a, const QString& tip, const QList<QKeySequence>& keys, const char* icon)
{
    if (icon)
        a->setIcon(QIcon(QStringLiteral(":/icons/%1.svg").arg(icon)));
    a->setShortcuts(keys);
    QString shown = tip;
    if (!keys.isEmpty())
        shown += QStringLiteral(" (%1)").arg(keys.front().toString(QKeySequence::NativeText));
    a->setToolTip(shown);
    a->setStatusTip(tip);
    return a;
}

QAction* make(QObject* parent, const QString& text, const QString& tip, const QList<QKeySequence>& keys,
              const char* icon = nullptr)
{
    return decorate(new QAction(text, parent), tip, keys, icon);
}

QKeySequence keypad(int key, int modifiers = 0) { return QKeySequence(Qt::KeypadModifier | modifiers | key); }

}  // namespace

EditorActions::EditorActions(QObject* parent, QUndoStack* undoStack)
{
    createFileActions(parent);
    createPointActions(parent, undoStack);
    createSuggestionActions(parent);
    createLipActions(parent);
    createViewActions(parent);
    createCameraActions(parent);
    createSurfaceAndHelpActions(parent);
}

void EditorActions::createFileActions(QObject* parent)
{
    open = make(parent, QObject::tr("&Open model..."),
                QObject::tr("Open a face model (VRML97, OBJ, PLY, STL, glTF, FBX, COLLADA)"), {QKeySequence::Open},
                "open");
    openPoints =
        make(parent, QObject::tr("Open &points..."), QObject::tr("Open a .fdp file and re-match it against the model"),
             {QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O)}, "open-points");
    save = make(parent, QObject::tr("&Save points"), QObject::tr("Save the feature points (.fdp)"),
                {QKeySequence::Save}, "save");
    saveAs = make(parent, QObject::tr("Save points &as..."), QObject::tr("Save the feature points under another name"),
                  {QKeySequence::SaveAs});
    exportVrml = make(parent, QObject::tr("&Export VRML97..."),
                      QObject::tr("Write the model as VRML97 for FMC; the points refer to it unchanged"), {});
    exportAnimated = make(parent, QObject::tr("Export &animated face..."),
                          QObject::tr("Write the face with its cloned motion: VRML97 that plays the test sequence, "
                                      "or glTF 2.0 with a morph target per FAP"),
                          {});
    exportAnimated->setEnabled(false);
    screenshot = make(parent, QObject::tr("Save &screenshot..."), QObject::tr("Save the 3D view as a PNG image"),
                      {QKeySequence(Qt::Key_F12)}, "screenshot");
    quit = make(parent, QObject::tr("&Quit"), QObject::tr("Quit fdpedit"), {QKeySequence::Quit});
    preferences =
        make(parent, QObject::tr("&Preferences..."), QObject::tr("Marker colours and size, background, navigation"),
             {QKeySequence(Qt::CTRL | Qt::Key_Comma)});
}

void EditorActions::createPointActions(QObject* parent, QUndoStack* undoStack)
{
    // The stack keeps their texts ("&Undo Define 8.3 on 0.5") and whether they are enabled.
    undo = decorate(undoStack->createUndoAction(parent, QObject::tr("&Undo")), QObject::tr("Undo the last point edit"),
                    {QKeySequence::Undo}, "undo");
    redo = decorate(undoStack->createRedoAction(parent, QObject::tr("&Redo")),
                    QObject::tr("Redo the point edit undone last"),
                    {QKeySequence::Redo, QKeySequence(Qt::CTRL | Qt::Key_Y)}, "redo");
    acceptPoint = make(parent, QObject::tr("&Accept vertex"),
                       QObject::tr("Put the current point on the picked vertex and go to the next open point"),
                       {QKeySequence(Qt::Key_Return), QKeySequence(Qt::Key_Enter)}, "accept");
    clearPoint = make(parent, QObject::tr("&Clear point"), QObject::tr("Undefine the current point"),
                      {QKeySequence(Qt::Key_Delete), QKeySequence(Qt::Key_Backspace)}, "clear");
    nextPoint = make(parent, QObject::tr("&Next point"), QObject::tr("The next point in step order"),
                     {QKeySequence(Qt::Key_PageDown), QKeySequence(Qt::Key_BracketRight)}, "next");
    previousPoint = make(parent, QObject::tr("&Previous point"), QObject::tr("The previous point in step order"),
                         {QKeySequence(Qt::Key_PageUp), QKeySequence(Qt::Key_BracketLeft)}, "previous");
    nextOpenPoint = make(parent, QObject::tr("Next &open point"),
                         QObject::tr("The next required point that is undefined or needs attention"),
                         {QKeySequence(Qt::SHIFT | Qt::Key_PageDown), QKeySequence(Qt::Key_N)});
    jumpToPoint = make(parent, QObject::tr("&Go to point..."), QObject::tr("Type a point id (8.3) or words to find"),
                       {QKeySequence(Qt::CTRL | Qt::Key_G), QKeySequence::Find});
    autoAccept = make(parent, QObject::tr("Accept on &click"),
                      QObject::tr("A click defines the current point at once (no Enter needed)"), {});
    autoAccept->setCheckable(true);
    validate = make(parent, QObject::tr("&Validate"), QObject::tr("Check the points the way FMC needs them"),
                    {QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_V)}, "validate");
    stepOrder = make(parent, QObject::tr("Step &order..."), QObject::tr("Your own order of the points"), {});
}

void EditorActions::createSuggestionActions(QObject* parent)
{
    suggest = make(parent, QObject::tr("&Suggest points"),
                   QObject::tr("The guide face proposes every undefined point; Enter accepts the current one"),
                   {QKeySequence(Qt::Key_G)}, "suggest");
    suggest->setCheckable(true);
    detect = make(parent, QObject::tr("&Detect points"),
                  QObject::tr("Find the face on the model and propose every point from it; press again to cancel"),
                  {QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_D)});
    acceptAllSuggestions = make(parent, QObject::tr("Accept all su&ggestions"),
                                QObject::tr("Define every undefined point at its suggestion (one undo step)"),
                                {QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Return)});
    acceptGroupSuggestions = make(parent, QObject::tr("Accept suggestions of this &group"),
                                  QObject::tr("Define the current group's undefined points at their suggestions"),
                                  {QKeySequence(Qt::SHIFT | Qt::Key_Return)});
    mirrorPoint = make(parent, QObject::tr("&Mirror point"),
                       QObject::tr("Put the current point's mirror partner (8.3 to 8.4) at the mirrored vertex"),
                       {QKeySequence(Qt::CTRL | Qt::Key_M)}, "mirror");
    mirrorSide = make(parent, QObject::tr("Mirror this &side"),
                      QObject::tr("Give every point of the current point's side its partner on the other side"),
                      {QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_M)});
}

void EditorActions::createLipActions(QObject* parent)
{
    lipMode =
        make(parent, QObject::tr("Check &lips"),
             QObject::tr("Lip mode: the upper and lower lip vertices FMC would move, the doubtful ones to decide"),
             {QKeySequence(Qt::CTRL | Qt::Key_L)}, "lips");
    lipMode->setCheckable(true);
    assignUpper = make(parent, QObject::tr("Assign to &upper lip"),
                       QObject::tr("Put the selected vertices on the upper lip"), {QKeySequence(Qt::Key_U)});
    assignLower = make(parent, QObject::tr("Assign to lo&wer lip"),
                       QObject::tr("Put the selected vertices on the lower lip"), {QKeySequence(Qt::Key_L)});
    selectUndecided = make(parent, QObject::tr("Select &doubtful"),
                           QObject::tr("Select the doubtful vertices not decided yet"), {QKeySequence(Qt::Key_D)});
    clearSelection = make(parent, QObject::tr("Select &none"), QObject::tr("Clear the selection"),
                          {QKeySequence(Qt::ALT | Qt::Key_A)});
    frameMouth = make(parent, QObject::tr("Frame &mouth"), QObject::tr("Fit the lip region in the view"),
                      {QKeySequence(Qt::Key_M)});
    isolateLips = make(parent, QObject::tr("Isolate &lip surface"),
                       QObject::tr("Show only the surface the lips are on, to reach the inner contour"),
                       {QKeySequence(Qt::SHIFT | Qt::Key_Slash)});
    hideUpperLip = make(parent, QObject::tr("Open mouth: hide &upper lip"),
                        QObject::tr("Cut away everything above the mouth line, to reach the lower lip's inner contour"),
                        {QKeySequence(Qt::SHIFT | Qt::Key_U)});
    hideLowerLip = make(parent, QObject::tr("Open mouth: hide lo&wer lip"),
                        QObject::tr("Cut away everything below the mouth line, to reach the upper lip's inner contour"),
                        {QKeySequence(Qt::SHIFT | Qt::Key_L)});
    openMouthMotion = make(parent, QObject::tr("Open the mo&uth (motion)"),
                           QObject::tr("Pose the jaw open with the cloned motion: a vertex on the wrong lip tears, "
                                       "the stretched triangles are marked"),
                           {QKeySequence(Qt::Key_O)});
    hideUpperLip->setCheckable(true);
    hideLowerLip->setCheckable(true);
    openMouthMotion->setCheckable(true);
    for (QAction* a : {assignUpper, assignLower, selectUndecided, clearSelection, frameMouth, isolateLips, hideUpperLip,
                       hideLowerLip, openMouthMotion})
        a->setEnabled(false);
}

void EditorActions::createViewActions(QObject* parent)
{
    modes = new QActionGroup(parent);
    textured = make(parent, QObject::tr("&Textured"), QObject::tr("Materials, lighting and textures"),
                    {QKeySequence(Qt::Key_6)}, "mode-textured");
    solid = make(parent, QObject::tr("&Solid"), QObject::tr("Neutral clay shading: the shape reads best"),
                 {QKeySequence(Qt::Key_5)}, "mode-solid");
    solidWireframe =
        make(parent, QObject::tr("Solid with &wireframe"), QObject::tr("Solid shading with the mesh edges over it"),
             {QKeySequence(Qt::Key_7)}, "mode-solid-wire");
    wireframe = make(parent, QObject::tr("&Wireframe"), QObject::tr("Edges only; hidden vertices can be picked"),
                     {QKeySequence(Qt::Key_4)}, "mode-wireframe");
    points =
        make(parent, QObject::tr("&Points"), QObject::tr("Vertices only"), {QKeySequence(Qt::Key_8)}, "mode-points");
    for (QAction* a : {textured, solid, solidWireframe, wireframe, points}) {
        a->setCheckable(true);
        modes->addAction(a);
    }
    textured->setChecked(true);
    xray = make(parent, QObject::tr("&X-ray"), QObject::tr("Markers and picking through the mesh"),
                {QKeySequence(Qt::ALT | Qt::Key_Z)}, "xray");
    xray->setCheckable(true);
    labels = make(parent, QObject::tr("Point &labels"), QObject::tr("Show feature point ids next to the markers"),
                  {QKeySequence(Qt::ALT | Qt::Key_L)}, "labels");
    labels->setCheckable(true);
}

void EditorActions::createCameraActions(QObject* parent)
{
    frameAll = make(parent, QObject::tr("&Frame all"), QObject::tr("Fit the whole model in the view"),
                    {QKeySequence(Qt::Key_Home), QKeySequence(Qt::Key_A | Qt::SHIFT)}, "frame-all");
    frameVertex = make(parent, QObject::tr("Frame &vertex"),
                       QObject::tr("Zoom in on the vertex under the cursor, or the one last picked"),
                       {keypad(Qt::Key_Period), QKeySequence(Qt::Key_F)});
    viewFront = make(parent, QObject::tr("&Front"), QObject::tr("Look at the face from the front"),
                     {keypad(Qt::Key_1), QKeySequence(Qt::ALT | Qt::Key_1)}, "view-front");
    viewBack = make(parent, QObject::tr("&Back"), QObject::tr("Look at the back of the head"),
                    {keypad(Qt::Key_1, Qt::CTRL), QKeySequence(Qt::ALT | Qt::CTRL | Qt::Key_1)});
    viewLeft = make(parent, QObject::tr("&Left side"), QObject::tr("The face's left side (the camera on +x)"),
                    {keypad(Qt::Key_3), QKeySequence(Qt::ALT | Qt::Key_3)}, "view-side");
    viewRight = make(parent, QObject::tr("&Right side"), QObject::tr("The face's right side (the camera on -x)"),
                     {keypad(Qt::Key_3, Qt::CTRL), QKeySequence(Qt::ALT | Qt::CTRL | Qt::Key_3)});
    viewTop = make(parent, QObject::tr("&Top"), QObject::tr("Look down on the head"),
                   {keypad(Qt::Key_7), QKeySequence(Qt::ALT | Qt::Key_7)}, "view-top");
    viewBottom = make(parent, QObject::tr("B&ottom"), QObject::tr("Look up at the chin"),
                      {keypad(Qt::Key_7, Qt::CTRL), QKeySequence(Qt::ALT | Qt::CTRL | Qt::Key_7)});
    projection = make(parent, QObject::tr("&Orthographic"), QObject::tr("Switch between perspective and orthographic"),
                      {keypad(Qt::Key_5), QKeySequence(Qt::ALT | Qt::Key_5)}, "projection");
    projection->setCheckable(true);
}

void EditorActions::createSurfaceAndHelpActions(QObject* parent)
{
    isolate = make(parent, QObject::tr("&Isolate surface"),
                   QObject::tr("Show only the surface under the cursor or selected in the list"),
                   {QKeySequence(Qt::Key_Slash)}, "isolate");
    hideSurface =
        make(parent, QObject::tr("&Hide surface"),
             QObject::tr("Hide the surface under the cursor or selected in the list"), {QKeySequence(Qt::Key_H)});
    showAll = make(parent, QObject::tr("Show &all surfaces"), QObject::tr("Show every surface again"),
                   {QKeySequence(Qt::ALT | Qt::Key_H)}, "show-all");

    shortcuts = make(parent, QObject::tr("&Keyboard and mouse..."), QObject::tr("Every shortcut and mouse control"),
                     {QKeySequence::HelpContents});
    about = make(parent, QObject::tr("&About fdpedit"), QObject::tr("Version and OpenGL information"), {});
}

QList<QAction*> EditorActions::all() const
{
    return {open,
            openPoints,
            save,
            saveAs,
            exportVrml,
            exportAnimated,
            screenshot,
            quit,
            preferences,
            undo,
            redo,
            acceptPoint,
            clearPoint,
            nextPoint,
            previousPoint,
            nextOpenPoint,
            jumpToPoint,
            autoAccept,
            validate,
            stepOrder,
            suggest,
            detect,
            acceptAllSuggestions,
            acceptGroupSuggestions,
            mirrorPoint,
            mirrorSide,
            lipMode,
            assignUpper,
            assignLower,
            selectUndecided,
            clearSelection,
            frameMouth,
            isolateLips,
            hideUpperLip,
            hideLowerLip,
            openMouthMotion,
            textured,
            solid,
            solidWireframe,
            wireframe,
            points,
            xray,
            labels,
            frameAll,
            frameVertex,
            viewFront,
            viewBack,
            viewLeft,
            viewRight,
            viewTop,
            viewBottom,
            projection,
            isolate,
            hideSurface,
            showAll,
            shortcuts,
            about};
}

QString EditorActions::modelFileFilter() { return QString::fromStdString(import::openDialogFilter()); }

}  // namespace fdp
