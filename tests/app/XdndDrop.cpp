// xdnd-drop WINDOW FILE...: drops the files on an X window as a file manager would, through the
// XDND protocol (version 5), for the window tests: xdotool moves and clicks but cannot drag files.
// The source is a window of its own that owns XdndSelection and hands over a text/uri-list.
// Exits 0 once the target said it finished, 1 when it refused or did not answer in 10 s.
#include <X11/Xatom.h>
#include <X11/Xlib.h>
#include <time.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace {

struct Atoms {
    Atom aware, enter, position, status, drop, finished, selection, copy, uri_list;
};

void sendToTarget(Display* display, Window target, Atom type, const long (&data)[5]) {
    XEvent event{};
    event.xclient.type = ClientMessage;
    event.xclient.display = display;
    event.xclient.window = target;
    event.xclient.message_type = type;
    event.xclient.format = 32;
    for (int k = 0; k < 5; ++k) event.xclient.data.l[k] = data[k];
    XSendEvent(display, target, False, NoEventMask, &event);
    XFlush(display);
}

// Hands the uri list to the target's XConvertSelection of XdndSelection.
void answerSelectionRequest(Display* display, const XSelectionRequestEvent& request, const std::string& uris) {
    XEvent reply{};
    reply.xselection.type = SelectionNotify;
    reply.xselection.display = display;
    reply.xselection.requestor = request.requestor;
    reply.xselection.selection = request.selection;
    reply.xselection.target = request.target;
    reply.xselection.time = request.time;
    reply.xselection.property = request.property;
    XChangeProperty(display, request.requestor, request.property, request.target, 8, PropModeReplace,
                    reinterpret_cast<const unsigned char*>(uris.data()), static_cast<int>(uris.size()));
    XSendEvent(display, request.requestor, False, NoEventMask, &reply);
    XFlush(display);
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: %s WINDOW FILE...\n", argv[0]);
        return 2;
    }
    Display* display = XOpenDisplay(nullptr);
    if (!display) {
        std::fprintf(stderr, "xdnd-drop: no display\n");
        return 1;
    }
    const Window target = std::strtoul(argv[1], nullptr, 0);
    const Atoms atoms{XInternAtom(display, "XdndAware", False),    XInternAtom(display, "XdndEnter", False),
                      XInternAtom(display, "XdndPosition", False), XInternAtom(display, "XdndStatus", False),
                      XInternAtom(display, "XdndDrop", False),     XInternAtom(display, "XdndFinished", False),
                      XInternAtom(display, "XdndSelection", False), XInternAtom(display, "XdndActionCopy", False),
                      XInternAtom(display, "text/uri-list", False)};
    std::string uris;
    for (int k = 2; k < argc; ++k) uris += std::string("file://") + argv[k] + "\r\n";

    const Window source = XCreateSimpleWindow(display, DefaultRootWindow(display), 0, 0, 1, 1, 0, 0, 0);
    XSetSelectionOwner(display, atoms.selection, source, CurrentTime);

    // Where to drop: the middle of the target, in root coordinates.
    XWindowAttributes attributes;
    XGetWindowAttributes(display, target, &attributes);
    int root_x = 0, root_y = 0;
    Window child;
    XTranslateCoordinates(display, target, DefaultRootWindow(display), attributes.width / 2, attributes.height / 2,
                          &root_x, &root_y, &child);

    const long version = 5;
    const long src = static_cast<long>(source);
    sendToTarget(display, target, atoms.enter, {src, version << 24, static_cast<long>(atoms.uri_list), 0, 0});
    sendToTarget(display, target, atoms.position,
                 {src, 0, (static_cast<long>(root_x) << 16) | root_y, CurrentTime, static_cast<long>(atoms.copy)});

    bool dropped = false;  // the target answers every position with a status; drop once
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (std::chrono::steady_clock::now() < deadline) {
        while (XPending(display)) {
            XEvent event;
            XNextEvent(display, &event);
            if (event.type == SelectionRequest) {
                answerSelectionRequest(display, event.xselectionrequest, uris);
            } else if (event.type == ClientMessage && event.xclient.message_type == atoms.status && !dropped) {
                if (!(event.xclient.data.l[1] & 1)) {
                    std::fprintf(stderr, "xdnd-drop: the window does not accept the files\n");
                    return 1;
                }
                sendToTarget(display, target, atoms.drop, {src, 0, CurrentTime, 0, 0});
                dropped = true;
            } else if (event.type == ClientMessage && event.xclient.message_type == atoms.finished) {
                XCloseDisplay(display);
                return 0;
            }
        }
        struct timespec pause = {0, 10'000'000};
        nanosleep(&pause, nullptr);
    }
    std::fprintf(stderr, "xdnd-drop: no answer from window 0x%lx\n", target);
    return 1;
}
