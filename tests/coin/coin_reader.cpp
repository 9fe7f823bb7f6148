#include "coin_reader.h"

#include <Inventor/SbViewportRegion.h>
#include <Inventor/SoDB.h>
#include <Inventor/SoInput.h>
#include <Inventor/SoPath.h>
#include <Inventor/SoPrimitiveVertex.h>
#include <Inventor/VRMLnodes/SoVRMLCoordinate.h>
#include <Inventor/VRMLnodes/SoVRMLCoordinateInterpolator.h>
#include <Inventor/VRMLnodes/SoVRMLTimeSensor.h>
#include <Inventor/engines/SoEngineOutput.h>
#include <Inventor/engines/SoNodeEngine.h>
#include <Inventor/VRMLnodes/SoVRMLGroup.h>
#include <Inventor/VRMLnodes/SoVRMLImageTexture.h>
#include <Inventor/VRMLnodes/SoVRMLIndexedFaceSet.h>
#include <Inventor/VRMLnodes/SoVRMLLOD.h>
#include <Inventor/actions/SoCallbackAction.h>
#include <Inventor/actions/SoSearchAction.h>
#include <Inventor/errors/SoDebugError.h>
#include <Inventor/errors/SoReadError.h>
#include <Inventor/lists/SoFieldList.h>
#include <Inventor/lists/SoPathList.h>

#include <filesystem>
#include <utility>

namespace fdp::coin {

namespace {

namespace fs = std::filesystem;

std::string g_coinMessages;

void collectCoinMessage(const SoError* error, void*)
{
    g_coinMessages += error->getDebugString().getString();
    g_coinMessages += "\n";
}

bool g_coinStarted = false;

void initCoin()
{
    if (g_coinStarted)
        return;
    SoDB::init();
    SoReadError::setHandlerCallback(collectCoinMessage, nullptr);
    SoDebugError::setHandlerCallback(collectCoinMessage, nullptr);
    g_coinStarted = true;
}

SoCallbackAction::Response onFaceSet(void* data, SoCallbackAction* action, const SoNode* node)
{
    auto& faceSets = *static_cast<std::vector<FaceSet>*>(data);
    const auto* ifs = static_cast<const SoVRMLIndexedFaceSet*>(node);
    FaceSet set;
    const SoNode* coordNode = ifs->coord.getValue();
    if (coordNode && coordNode->isOfType(SoVRMLCoordinate::getClassTypeId())) {
        const SoMFVec3f& point = static_cast<const SoVRMLCoordinate*>(coordNode)->point;
        const SbMatrix& m = action->getModelMatrix();  // row vectors: p' = p * m
        set.pointCount = std::size_t(point.getNum());
        set.points.reserve(set.pointCount);
        for (int i = 0; i < point.getNum(); ++i) {
            const double p[3] = {point[i][0], point[i][1], point[i][2]};
            double out[4];
            for (int c = 0; c < 4; ++c)
                out[c] = p[0] * m[0][c] + p[1] * m[1][c] + p[2] * m[2][c] + m[3][c];
            set.points.emplace_back(out[0] / out[3], out[1] / out[3], out[2] / out[3]);
        }
    }
    faceSets.push_back(std::move(set));
    return SoCallbackAction::CONTINUE;
}

// Only geometry is compared, and an ImageTexture reached by the action makes Coin read its image (and keep
// memory a leak checker reports), so textures are not traversed.
SoCallbackAction::Response skipTexture(void*, SoCallbackAction*, const SoNode*) { return SoCallbackAction::PRUNE; }

void onTriangle(void* data, SoCallbackAction*, const SoPrimitiveVertex*, const SoPrimitiveVertex*,
                const SoPrimitiveVertex*)
{
    auto& faceSets = *static_cast<std::vector<FaceSet>*>(data);
    if (!faceSets.empty())
        ++faceSets.back().triangleCount;
}

// fdpedit shows the first level of every LOD; an empty range makes Coin do the same.
void takeFirstLevelOfEveryLod(SoNode* root)
{
    SoSearchAction search;
    search.setType(SoVRMLLOD::getClassTypeId());
    search.setInterest(SoSearchAction::ALL);
    search.setSearchingAll(TRUE);
    search.apply(root);
    const SoPathList& paths = search.getPaths();
    for (int i = 0; i < paths.getLength(); ++i)
        static_cast<SoVRMLLOD*>(paths[i]->getTail())->range.setNum(0);
}

// Reads what `input` holds and collects its face sets; `firstLevel` clears the LOD ranges first.
CoinScene readCoin(SoInput& input, bool firstLevel)
{
    CoinScene out;
    g_coinMessages.clear();
    if (SoVRMLGroup* root = SoDB::readAllVRML(&input)) {
        root->ref();
        if (firstLevel)
            takeFirstLevelOfEveryLod(root);
        SoCallbackAction action{SbViewportRegion(640, 480)};
        action.addPreCallback(SoVRMLIndexedFaceSet::getClassTypeId(), onFaceSet, &out.faceSets);
        action.addTriangleCallback(SoVRMLIndexedFaceSet::getClassTypeId(), onTriangle, &out.faceSets);
        action.addPreCallback(SoVRMLImageTexture::getClassTypeId(), skipTexture, nullptr);
        action.apply(root);
        root->unref();
        out.ok = true;
    }
    out.messages = g_coinMessages;
    return out;
}

}  // namespace

CoinScene readWithCoin(const std::string& path)
{
    initCoin();
    const std::string folder = fs::path(path).parent_path().string();
    SoInput::addDirectoryFirst(folder.c_str());
    SoInput input;
    CoinScene out;
    if (input.openFile(path.c_str()))
        out = readCoin(input, true);
    else
        out.messages = g_coinMessages;
    input.closeFile();
    SoInput::removeDirectory(folder.c_str());
    return out;
}

CoinScene readTextWithCoin(const std::string& text, bool firstLevel)
{
    initCoin();
    SoInput input;
    input.setBuffer(text.data(), text.size());
    return readCoin(input, firstLevel);
}

namespace {

// Every node of `type` under `root`, in traversal order.
std::vector<SoNode*> nodesOfType(SoNode* root, SoType type)
{
    SoSearchAction search;
    search.setType(type);
    search.setInterest(SoSearchAction::ALL);
    search.setSearchingAll(TRUE);
    search.apply(root);
    std::vector<SoNode*> nodes;
    const SoPathList& paths = search.getPaths();
    for (int i = 0; i < paths.getLength(); ++i)
        nodes.push_back(paths[i]->getTail());
    return nodes;
}

// The DEF name of the node engine that drives `field` through a ROUTE, or empty.
std::string routedFrom(const SoField& field)
{
    SoEngineOutput* output = nullptr;
    if (!field.getConnectedEngine(output) || !output || !output->getNodeContainer())
        return {};
    return output->getNodeContainer()->getName().getString();
}

void collectAnimation(SoNode* root, CoinAnimation& out)
{
    out.faceSets = nodesOfType(root, SoVRMLIndexedFaceSet::getClassTypeId()).size();
    for (SoNode* node : nodesOfType(root, SoVRMLCoordinateInterpolator::getClassTypeId())) {
        auto* interpolator = static_cast<SoVRMLCoordinateInterpolator*>(node);
        // The Coordinates sit in IndexedFaceSet.coord, where a search does not look: follow the ROUTE forward.
        SoFieldList targets;
        std::string valueTo;
        if (interpolator->value_changed.getForwardConnections(targets) > 0 && targets[0]->getContainer())
            valueTo = targets[0]->getContainer()->getName().getString();
        out.interpolators.push_back({interpolator->getName().getString(), std::size_t(interpolator->key.getNum()),
                                     std::size_t(interpolator->keyValue.getNum()),
                                     routedFrom(interpolator->set_fraction), valueTo});
    }
    for (SoNode* node : nodesOfType(root, SoVRMLTimeSensor::getClassTypeId())) {
        auto* sensor = static_cast<SoVRMLTimeSensor*>(node);
        out.timeSensors.push_back({sensor->getName().getString(), sensor->loop.getValue() != FALSE,
                                   sensor->cycleInterval.getValue().getValue()});
    }
}

}  // namespace

CoinAnimation readAnimationWithCoin(const std::string& path)
{
    initCoin();
    g_coinMessages.clear();
    CoinAnimation out;
    SoInput input;
    if (input.openFile(path.c_str())) {
        if (SoVRMLGroup* root = SoDB::readAllVRML(&input)) {
            root->ref();
            collectAnimation(root, out);
            root->unref();
            out.ok = true;
        }
    }
    input.closeFile();
    out.messages = g_coinMessages;
    return out;
}

void finishCoin()
{
    if (g_coinStarted)
        SoDB::finish();
    g_coinStarted = false;
}

}  // namespace fdp::coin
