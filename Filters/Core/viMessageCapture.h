// Collects the error and warning messages of VTK objects instead of letting
// them print: the tests read what a filter said, and the cores that run
// VTK's own filters (the phantom's surface extraction) turn what those said
// into their own error sentence. The only error capture in the suite.
#ifndef viMessageCapture_h
#define viMessageCapture_h

#include "VirtualInterventionFiltersModule.h"

#include <vtkCommand.h>

#include <string>
#include <vector>

class vtkObject;

namespace vi
{

class VIRTUALINTERVENTIONFILTERS_EXPORT MessageCapture : public vtkCommand
{
public:
  static MessageCapture* New() { return new MessageCapture; }
  void Execute(vtkObject* caller, unsigned long event, void* data) override;

  // Listens to the ErrorEvent and WarningEvent of `object`.
  void Watch(vtkObject* object);

  // The text of a message without VTK's "ERROR: In file, line N\nclass (0x..): "
  // preamble, for quoting it in a sentence of our own.
  static std::string Sentence(const std::string& message);

  std::vector<std::string> Errors;
  std::vector<std::string> Warnings;

protected:
  MessageCapture() = default;
};

} // namespace vi

#endif
