// coin_counts FILE...: what Coin3D reads of each file, one line each, for scripts/real-files-check:
//   ok <TAB> FILE <TAB> face sets <TAB> points of each face set, space-separated
//   refused <TAB> FILE <TAB> Coin's first message
// Face sets are counted as the differential test counts them (coin_reader.h): one per IndexedFaceSet instance
// in traversal order, every LOD at its first level. Exit status 0 when every file was read, 1 otherwise.

#include "coin_reader.h"

#include <cstdio>
#include <string>

int main(int argc, char** argv)
{
    if (argc < 2) {
        std::fprintf(stderr, "usage: coin_counts FILE...\n");
        return 2;
    }
    int status = 0;
    for (int i = 1; i < argc; ++i) {
        const fdp::coin::CoinScene scene = fdp::coin::readWithCoin(argv[i]);
        if (!scene.ok) {
            std::string first = scene.messages.substr(0, scene.messages.find('\n'));
            std::printf("refused\t%s\t%s\n", argv[i], first.empty() ? "(no message)" : first.c_str());
            status = 1;
            continue;
        }
        std::string points;
        for (const fdp::coin::FaceSet& set : scene.faceSets)
            points += (points.empty() ? "" : " ") + std::to_string(set.pointCount);
        std::printf("ok\t%s\t%zu\t%s\n", argv[i], scene.faceSets.size(), points.c_str());
    }
    fdp::coin::finishCoin();
    return status;
}
